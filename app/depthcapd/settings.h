// ServiceSettings: everything the daemon's service needs. `config` is the
// configuration as read (the config file, default /etc/depthcap/depthcap.toml, then
// the command-line shortcuts, then the --set overrides: options.h); its fields, with
// their units, ranges and defaults, are DaemonConfig's (lib/config/daemon_config.h).
// The other fields exist on the command line only.
#pragma once

#include <cstdint>

#include "lib/config/daemon_config.h"

namespace depthcap::daemon {

struct ServiceSettings {
  DaemonConfig config;
  // Command line only.
  uint64_t max_frames = 0;     // stop after this many frames; 0 = never
  bool deterministic = false;  // stepped replay, no drops, heartbeat by frame count
  bool stats = false;          // print latency and drop figures at exit
};

}  // namespace depthcap::daemon
