# Encoding one frame (one user, 15 joints, a matched motion) per OSC profile.
add_executable(depthcap_osc_bench osc_bench.cc)
depthcap_target_defaults(depthcap_osc_bench)
target_link_libraries(depthcap_osc_bench PRIVATE depthcap_osc benchmark::benchmark)
