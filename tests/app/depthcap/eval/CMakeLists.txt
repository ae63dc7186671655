depthcap_test(eval_test SOURCES untaken_test.cc run_test.cc DEPS depthcap_eval depthcap_test_io)
