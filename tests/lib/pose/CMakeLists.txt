depthcap_test(pose_test SOURCES retarget_test.cc refine_test.cc silhouette_test.cc DEPS depthcap_pose)
