# OSC encoding: the daemon's frames, events and heartbeat as datagrams, per target
# profile (docs/osc.md). Bytes only, our own OSC writer (not oscpack: it aborts on
# arm64, see messages.h); platform/net sends them.
depthcap_library(depthcap_osc
  SOURCES messages.cc encoder.cc packet.cc convert.cc profile_depthcap.cc profile_osceleton.cc
          profile_touchdesigner.cc
  DEPS depthcap_core)
