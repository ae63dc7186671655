depthcap_test(core_test SOURCES core_test.cc DEPS depthcap_core)
