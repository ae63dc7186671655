depthcap_test(track_test
  SOURCES assignment_test.cc tracker_test.cc id_switches_test.cc
  DEPS depthcap_track)
