depthcap_test(track_test
  SOURCES assignment_test.cc
  DEPS depthcap_track)
