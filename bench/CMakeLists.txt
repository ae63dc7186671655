# Google Benchmark programs (DEPTHCAP_BENCHMARKS), one per stage; run them from
# build/bench/. They time stages in isolation; `depthcap bench` times the whole
# per-frame path on real frames.
include(segment.cmake)
include(descriptor.cmake)
include(skeleton.cmake)
include(store.cmake)
include(load.cmake)
include(match.cmake)
include(pose.cmake)
include(osc.cmake)
include(track.cmake)
