# Matching: DTW (full oracle and pruned), the FLANN frame index, the streaming matcher.
depthcap_library(depthcap_match
  SOURCES dtw.cc frame_index.cc feature_database.cc features.cc shortlist.cc matcher.cc
  DEPS depthcap_core depthcap_store dep::opencv)
