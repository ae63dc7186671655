# systemd integration: sd_notify (readiness, status, watchdog, reload), journald log
# priorities, and signals through a signalfd.
depthcap_library(depthcap_systemd
  SOURCES notify.cc log.cc signals.cc
  DEPS depthcap_core PkgConfig::SYSTEMD)
