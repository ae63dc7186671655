depthcap_test(skeleton_test
  SOURCES ${PROJECT_SOURCE_DIR}/tests/support/stick_figure.cc morphological_skeleton_test.cc real_msr_test.cc
  DEPS depthcap_skeleton depthcap_io)
