# Generated rooms as a Kinect v1-like camera sees them, and a person compositor.
depthcap_library(depthcap_synth
  SOURCES room.cc composite.cc people.cc
  DEPS depthcap_core)
