# Micro benchmark: contour extraction + fixed-point descriptor.
add_executable(depthcap_descriptor_bench descriptor_bench.cc)
depthcap_target_defaults(depthcap_descriptor_bench)
target_link_libraries(depthcap_descriptor_bench PRIVATE depthcap_descriptor benchmark::benchmark)
