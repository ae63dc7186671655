// depthcapd's command line. Precedence, lowest first: built-in defaults, the config
// file, the shortcuts (--camera, --database, --runtime-dir, --target: any --target
// replaces the config's targets), then the --set overrides in order. So an override
// can refine a shortcut: `--target osceleton@H:P --set target.0.units=m`
// sets the units of that target. --deterministic's stepped replay comes last and
// refuses an override of camera.realtime or camera.repeat (it would be ignored).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/depthcapd/settings.h"
#include "lib/core/status.h"

namespace depthcap::daemon {

inline constexpr const char* kDefaultConfigPath = "/etc/depthcap/depthcap.toml";

struct CommandLine {
  enum class Action { kRun, kHelp, kVersion, kCheckConfig };
  Action action = Action::kRun;
  std::string config_path = kDefaultConfigPath;
  bool config_given = false;              // --config or --check-config FILE: the file must exist
  std::optional<std::string> check_path;  // --check-config FILE (also config_path once parsed)
  std::vector<std::string> overrides;     // --set section.key=value, in order
  // --camera (an .oni path), --database, --runtime-dir: a relative path is made
  // absolute against the working directory (the config's and --set's must be absolute).
  std::optional<std::string> camera, database, runtime_dir;
  std::vector<std::string> targets;  // --target profile@host:port
  uint64_t frames = 0;               // --frames N (at least 1); 0 = not given, run until stopped
  bool deterministic = false;
  bool stats = false;
};

// InvalidArgument naming the bad argument (a usage error: exit 2): an unknown option
// (with the option it likely misspells), a missing value, a --set that is not
// SECTION.KEY=VALUE (its key and value are checked with the config), a --target that
// is not PROFILE@HOST:PORT or repeats an earlier one, --frames that is not a count of
// at least 1. --check-config checks config_path: its FILE (the next word unless that
// starts with '-'), else --config's, else the default; --check-config FILE with a
// --config of another file is refused.
Result<CommandLine> ParseCommandLine(const std::vector<std::string>& args);

// "depthcap@127.0.0.1:9000" (profile optional: "127.0.0.1:9000" is depthcap);
// InvalidArgument for another form, a port outside 1..65535 or an unknown profile.
Result<TargetConfig> ParseTargetShortcut(const std::string& text);

// The shortcuts, then the --set overrides in order, onto `config` as read from the
// file. A shortcut is checked as --set of its key is (--camera: camera.uri,
// --database: database.path, --runtime-dir: database.runtime_dir: "" is refused);
// its relative path was made absolute against the working directory by
// ParseCommandLine, at start. InvalidArgument naming the argument (a bad --target, a
// shortcut or override that does not apply) leaves *config unchanged.
Status ApplyConfigOptions(const CommandLine& line, DaemonConfig* config);

// The command-line-only options (--frames, --deterministic, --stats) onto settings
// whose config ApplyConfigOptions made; InvalidArgument when --deterministic meets
// an override of camera.realtime or camera.repeat.
Status ApplyCommandLine(const CommandLine& line, ServiceSettings* settings);

// The --help text.
std::string UsageText();

}  // namespace depthcap::daemon
