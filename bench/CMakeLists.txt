# Google Benchmark programs (DEPTHCAP_BENCHMARKS).
include(descriptor.cmake)
include(store.cmake)
