# Micro benchmark: SegmentPerson on generated rooms at 320x240 and 640x480.
add_executable(depthcap_segment_bench segment_bench.cc)
depthcap_target_defaults(depthcap_segment_bench)
target_link_libraries(depthcap_segment_bench PRIVATE depthcap_segment depthcap_synth benchmark::benchmark)

# Micro benchmark: the generated rooms' sensor model (the virtual camera's per-frame cost).
add_executable(depthcap_room_bench room_bench.cc)
depthcap_target_defaults(depthcap_room_bench)
target_link_libraries(depthcap_room_bench PRIVATE depthcap_synth benchmark::benchmark)
