depthcap_test(skeleton_test
  SOURCES stick_figure.cc morphological_skeleton_test.cc
  DEPS depthcap_skeleton)
