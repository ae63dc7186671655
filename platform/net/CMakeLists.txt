# UDP: datagrams out to OSC targets, never blocking the frame loop.
depthcap_library(depthcap_net SOURCES udp_sender.cc DEPS depthcap_core)
