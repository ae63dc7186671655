# Micro benchmark: DTW against the oracle on 10^5 pairs, DTW 1-NN (full, banded, pruned),
# the FLANN frame index against brute force and the streaming matcher at 10^4..10^6 frames.
add_executable(depthcap_match_bench match_bench.cc)
depthcap_target_defaults(depthcap_match_bench)
target_link_libraries(depthcap_match_bench PRIVATE depthcap_match depthcap_io depthcap_segment depthcap_descriptor
                      benchmark::benchmark)
target_compile_definitions(depthcap_match_bench PRIVATE DEPTHCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
