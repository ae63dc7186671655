add_library(depthcap_test_io STATIC mat_writer.cc)
depthcap_target_defaults(depthcap_test_io)
target_link_libraries(depthcap_test_io PUBLIC dep::matio ZLIB::ZLIB)

depthcap_test(io_test
  SOURCES msr_depth_test.cc mat_structure_test.cc msr_skeleton_test.cc raw_u16_test.cc msr_real_data_test.cc
  DEPS depthcap_io depthcap_test_io)
