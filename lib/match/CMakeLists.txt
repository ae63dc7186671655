# Matching: DTW (full oracle and pruned), the FLANN frame index, the streaming matcher.
depthcap_library(depthcap_match
  SOURCES dtw.cc frame_index.cc feature_database.cc features.cc shortlist.cc matcher.cc
  DEPS depthcap_core depthcap_segment depthcap_store dep::opencv)
# The DTW inner loop (FrameCost over 16-30 uint16 values per cell) is where matching
# spends its time; -O3 lets GCC vectorise it (integer arithmetic: the same results).
# The index build's mean and variance loops over a node's sampled points (FLANN's
# KDTreeIndex::meanSplit, compiled here) likewise: -O3 vectorises them across the
# dimensions, each dimension's float sums in the same order, so the same trees.
set_source_files_properties(dtw.cc frame_index.cc PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
