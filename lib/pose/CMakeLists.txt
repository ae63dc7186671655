# Pose: the matched skeleton placed onto the live person, fused with the live one.
depthcap_library(depthcap_pose
  SOURCES retarget.cc refine.cc silhouette.cc
  DEPS depthcap_core depthcap_store)
