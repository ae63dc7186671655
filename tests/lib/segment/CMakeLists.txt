depthcap_test(segment_test
  SOURCES threshold_test.cc components_test.cc segment_test.cc room_test.cc msr_segment_test.cc kinect_raw_segment_test.cc
          performer_segment_test.cc people_test.cc planarity_test.cc background_test.cc
  DEPS depthcap_segment depthcap_synth depthcap_io depthcap_performer)
