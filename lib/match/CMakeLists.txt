# Matching: DTW (full oracle and pruned), the FLANN frame index, the streaming matcher.
depthcap_library(depthcap_match
  SOURCES dtw.cc frame_index.cc feature_database.cc features.cc shortlist.cc matcher.cc
  DEPS depthcap_core depthcap_segment depthcap_store dep::opencv)
# The DTW inner loop (FrameCost over 16-30 uint16 values per cell) is where matching
# spends its time; -O3 lets GCC vectorise it (integer arithmetic: the same results).
set_source_files_properties(dtw.cc PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
