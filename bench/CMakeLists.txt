# Google Benchmark programs (DEPTHCAP_BENCHMARKS).
include(descriptor.cmake)
include(skeleton.cmake)
