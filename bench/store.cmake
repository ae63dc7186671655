# Loading a motion database into memory (10^4 and 10^5 frames), and the checks.
add_executable(depthcap_store_bench store_bench.cc)
depthcap_target_defaults(depthcap_store_bench)
target_link_libraries(depthcap_store_bench PRIVATE depthcap_store dep::sqlite benchmark::benchmark)
