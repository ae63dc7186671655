depthcap_test(enroll_test SOURCES enroll_test.cc DEPS depthcap_enroll depthcap_forest)
