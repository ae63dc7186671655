# Micro benchmark: the multi-person tracker (lib/track) per frame at 1, 2, 4 and 6
# people walking back and forth across each other, and 10 detections with max_users 4.
add_executable(depthcap_track_bench track_bench.cc)
depthcap_target_defaults(depthcap_track_bench)
target_link_libraries(depthcap_track_bench PRIVATE depthcap_track benchmark::benchmark)
