depthcap_test(io_test
  SOURCES msr_depth_test.cc mat_structure_test.cc msr_skeleton_test.cc raw_u16_test.cc msr_real_data_test.cc
  DEPS depthcap_io depthcap_test_io)
