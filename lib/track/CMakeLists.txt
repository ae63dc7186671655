# Several people at once: per-frame person detections in, stable user ids and
# enter/leave events out (gated optimal assignment with a constant-velocity
# prediction), and the id-switch count of a tracker against exact truth.
depthcap_library(depthcap_track
  SOURCES assignment.cc tracker.cc id_switches.cc
  DEPS depthcap_core)
