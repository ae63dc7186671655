# The daemon's database load in parts, on a database file named by DEPTHCAP_LOAD_DB
# (tools/make-load-db makes one of 10^5 frames).
add_executable(depthcap_load_bench load_bench.cc)
depthcap_target_defaults(depthcap_load_bench)
target_link_libraries(depthcap_load_bench PRIVATE depthcap_pipeline depthcap_store benchmark::benchmark)
