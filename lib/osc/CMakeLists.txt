# OSC encoding: the daemon's frames, events and heartbeat as datagrams, per target
# profile (docs/osc.md). Bytes only; platform/net sends them.
depthcap_library(depthcap_osc
  SOURCES messages.cc encoder.cc packet.cc convert.cc profile_depthcap.cc profile_osceleton.cc
          profile_touchdesigner.cc
  DEPS depthcap_core dep::oscpack)
