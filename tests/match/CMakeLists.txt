depthcap_test(match_test
  SOURCES dtw_test.cc
  DEPS depthcap_match)
