// ServiceSettings: everything the daemon's service needs, from the config file
// (default /etc/depthcap/depthcap.toml), its --set overrides and the command-line
// shortcuts (options.h). Units on every field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/config/daemon_config.h"
#include "lib/core/skeleton.h"

namespace depthcap::daemon {

// One OSC target, as the config file spells it (lib/config/daemon_config.h).
using TargetSettings = TargetConfig;

struct ServiceSettings {
  // Camera: an OpenNI2 URI ("" = the first device), .oni file or virtual camera.
  std::string camera_uri;
  bool camera_realtime = true;       // .oni files: real time (else stepped)
  bool camera_repeat = false;        // .oni files: start over at the end
  int camera_timeout_ms = 2000;      // no frame for this long = camera lost
  double reconnect_min_s = 0.5;      // back-off between reopen attempts, seconds
  double reconnect_max_s = 30.0;
  // Database and runtime files.
  std::string database_path = "/var/lib/depthcap/motions.db";
  std::string runtime_dir = "/run/depthcapd";  // database.identity goes here
  // Matching.
  size_t window = 8;                 // live frames matched together
  size_t shortlist = 16;             // candidate motions (0 = all, no index)
  double max_cost = 0;               // no-match above this RMS feature distance per
                                     // frame (the match_cost unit); 0 = no limit
  std::string features = "body";     // paper | both_signs | shape | skeleton | body (feature_names.h)
  // Output.
  double heartbeat_hz = 1.0;         // status messages per second; 0 = none
  std::vector<TargetSettings> targets;
  std::string log_level = "info";    // error | warning | notice | info | debug
  // Command line only.
  uint64_t max_frames = 0;           // stop after this many frames; 0 = never
  bool deterministic = false;        // stepped replay, no drops, heartbeat by frame count
  bool stats = false;                // print latency and drop figures at exit
};

}  // namespace depthcap::daemon
