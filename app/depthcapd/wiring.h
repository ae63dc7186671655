// The daemon's connections to the config reader, the OSC encoder and UDP sender,
// systemd's notify protocol, signals and journald logging: everything main.cc needs
// besides the service itself, behind these few functions.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/depthcapd/manager.h"
#include "app/depthcapd/options.h"
#include "app/depthcapd/output.h"
#include "app/depthcapd/settings.h"
#include "lib/core/status.h"

namespace depthcap::daemon {

// Settings from the config file (line.config_path; a missing default file gives the
// built-in defaults), then the shortcuts and line.overrides (ApplyConfigOptions).
// The command-line-only options are not applied here (ApplyCommandLine).
Result<ServiceSettings> LoadSettings(const CommandLine& line);

// --check-config: what a start with `line` would check before opening anything (the
// config file, the shortcuts and --set overrides, the command-line-only options,
// CheckSettings), without starting. Prints every diagnostic on stderr, or
// "FILE: ok (N targets)" on stdout; returns the exit code, 0 or 1. A default config
// path with no file there is said, and checked as the built-in defaults.
int CheckConfig(const CommandLine& line);

// What the start (and a reload) refuses in settings the config checker accepted:
// InvalidArgument naming the setting (a malformed camera.uri, CheckCameraUri; the
// matching features as model options).
Status CheckSettings(const ServiceSettings& settings);

// A depthcap-virtual:// URI the virtual camera would refuse: its parser's problem
// (an unknown kind or option, a bad number, a missing file=) or a synthetic motion
// that is not built in; InvalidArgument "camera.uri: URI: ...". Other URIs (a device,
// an .oni path) and a well-formed URI whose file is missing are Ok: a camera that is
// not there yet is waited for, not refused.
Status CheckCameraUri(const std::string& uri);

// One output per configured target (profile, units (none given: the profile's own,
// osc::DefaultUnits), mirroring, joints, heartbeat, datagram limit, bundles, UDP).
Result<std::vector<std::unique_ptr<OutputTarget>>> MakeTargets(const std::vector<TargetConfig>& targets);

// systemd's notify protocol ($NOTIFY_SOCKET; nothing without it).
std::unique_ptr<ServiceManager> MakeServiceManager();

// journald-priority lines on stderr, at `level` and above. *set_level (when not
// null) changes that level later (a log.level name; an unknown one is ignored), from
// any thread.
LogFn MakeLogger(const std::string& level, std::function<void(const std::string&)>* set_level = nullptr);

// Blocks SIGHUP, SIGTERM, SIGINT (and ignores SIGPIPE) for the whole process; must
// be created before any other thread. Watch() runs a thread that calls on_reload for
// SIGHUP and on_stop for SIGTERM/SIGINT until the watcher is destroyed.
class SignalWatcher {
 public:
  SignalWatcher();
  ~SignalWatcher();
  void Watch(std::function<void()> on_stop, std::function<void()> on_reload);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace depthcap::daemon
