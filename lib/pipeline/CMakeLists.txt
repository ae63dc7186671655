# The live pipeline: one depth frame in, one person's pose and recognised motion out
# (segment -> descriptor -> skeleton -> features -> streaming match -> retarget/fuse),
# against an immutable MatchingModel that a reload swaps between frames.
depthcap_library(depthcap_pipeline
  SOURCES feature_names.cc matching_model.cc presence.cc user_pipeline.cc multi_pipeline.cc
  DEPS depthcap_core depthcap_segment depthcap_descriptor depthcap_skeleton depthcap_match depthcap_pose
       depthcap_store depthcap_forest depthcap_track)
