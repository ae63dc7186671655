depthcap_test(fixed_test SOURCES fixed_test.cc DEPS depthcap_fixed)
