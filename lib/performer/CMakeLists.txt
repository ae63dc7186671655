# The synthetic performer: an articulated body, procedural and BVH motions, and a
# depth renderer into generated rooms, with exact ground truth.
depthcap_library(depthcap_performer
  SOURCES body.cc motion.cc procedural.cc shapes.cc render.cc scene.cc bvh.cc bvh_motion.cc
  DEPS depthcap_core depthcap_synth depthcap_io)
