# Skeleton by morphology (the paper's section 2.3): torso by opening, shoulders and
# hips by width scans, head above the neck, limbs by geodesic search; 3D by pinhole.
# The live skeleton: that one, or the learned joint estimator's (lib/forest).
depthcap_library(depthcap_skeleton
  SOURCES morphological_skeleton.cc body_image.cc torso.cc geodesic.cc limbs.cc joint_depth.cc forward_hand.cc
          live_skeleton.cc
  DEPS depthcap_core depthcap_forest dep::opencv)
