depthcap_test(descriptor_test
  SOURCES descriptor_test.cc accuracy_test.cc invariance_test.cc golden_test.cc real_frames_test.cc
          projection_test.cc
  DEPS depthcap_descriptor depthcap_descriptor_reference)
