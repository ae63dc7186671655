depthcap_test(match_test
  SOURCES dtw_test.cc features_test.cc frame_index_test.cc matcher_test.cc shortlist_test.cc
  DEPS depthcap_match)
