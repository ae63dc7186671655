# Micro benchmark: the pose's silhouette weights (the person's view, one candidate's
# fit, RefinePose over LearnedPoseRecipe()'s pool) on a drawn figure at 320x240 and 640x480.
add_executable(depthcap_pose_bench pose_bench.cc ${PROJECT_SOURCE_DIR}/tests/support/stick_figure.cc)
depthcap_target_defaults(depthcap_pose_bench)
target_link_libraries(depthcap_pose_bench PRIVATE depthcap_pose benchmark::benchmark)
