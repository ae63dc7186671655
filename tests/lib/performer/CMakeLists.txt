depthcap_test(performer_test
  SOURCES body_test.cc motion_test.cc render_test.cc scene_test.cc bvh_test.cc bvh_real_data_test.cc
  DEPS depthcap_performer)
