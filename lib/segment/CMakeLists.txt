# Background removal: eq. (1) iterative threshold, floor plane, person region.
depthcap_library(depthcap_segment
  SOURCES threshold.cc floor.cc components.cc planarity.cc segment_steps.cc segment.cc people.cc background.cc
  DEPS depthcap_core dep::opencv)
