# Matching: DTW (full oracle and pruned), the FLANN frame index, the streaming matcher.
depthcap_library(depthcap_match
  SOURCES dtw.cc frame_index.cc feature_database.cc features.cc shortlist.cc matcher.cc
  DEPS depthcap_core depthcap_segment depthcap_store dep::opencv)
# At -O3 with the other per-frame libraries (cmake/Targets.cmake): the DTW inner loop
# (FrameCost over 16-30 uint16 values per cell), where matching spends its time, and
# the index build's mean and variance loops over a node's sampled points (FLANN's
# KDTreeIndex::meanSplit, a template compiled in frame_index.cc) are vectorised, the
# latter across the dimensions with each dimension's float sums in the same order: the
# same results and the same trees (tests/lib/match/frame_index_test.cc).
