# Micro benchmark: the morphological skeleton on a synthetic figure at 320x240 and
# 640x480.
add_executable(depthcap_skeleton_bench skeleton_bench.cc ${PROJECT_SOURCE_DIR}/tests/support/stick_figure.cc)
depthcap_target_defaults(depthcap_skeleton_bench)
target_link_libraries(depthcap_skeleton_bench PRIVATE depthcap_skeleton benchmark::benchmark)
