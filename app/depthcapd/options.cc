#include "app/depthcapd/options.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <string_view>
#include <utility>

#include "lib/config/did_you_mean.h"
#include "lib/osc/messages.h"

namespace depthcap::daemon {
namespace {

bool ParseUnsigned(const std::string& text, uint64_t* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

// Options that take a value: "--name VALUE" or "--name=VALUE".
bool TakeValue(const std::vector<std::string>& args, size_t* i, const std::string& name, std::string* value,
               Status* error) {
  const std::string& a = args[*i];
  if (a.rfind(name + "=", 0) == 0) {
    *value = a.substr(name.size() + 1);
    return true;
  }
  if (a != name) return false;
  if (*i + 1 >= args.size()) {
    *error = Status::InvalidArgument(name + ": needs a value");
    return true;
  }
  *value = args[++*i];
  return true;
}

// --check-config [FILE] / --check-config=FILE: the file is the next word unless that
// is an option ("--check-config --config FILE" names it with --config).
Status TakeCheckFile(const std::vector<std::string>& args, size_t* i, CommandLine* line) {
  const std::string& a = args[*i];
  std::string file;
  if (const size_t equals = a.find('='); equals != std::string::npos) {
    file = a.substr(equals + 1);
    if (file.empty()) return Status::InvalidArgument("--check-config=: needs a file (or write --check-config alone)");
  } else if (*i + 1 < args.size() && args[*i + 1].rfind("-", 0) != 0) {
    file = args[++*i];
  }
  if (!file.empty()) line->check_path = file;
  return Status::Ok();
}

// The file to check: --check-config FILE or --config FILE (the same one, if both).
Status SettleCheckPath(CommandLine* line) {
  if (!line->check_path) return Status::Ok();
  if (line->config_given && line->config_path != *line->check_path) {
    return Status::InvalidArgument("--check-config " + *line->check_path + " and --config " + line->config_path +
                                   " name two files: give one (--check-config FILE or --check-config --config FILE)");
  }
  line->config_path = *line->check_path;
  line->config_given = true;
  return Status::Ok();
}

// A shortcut's relative path made absolute against the working directory: the
// command line's paths are its caller's (the config's must be absolute). "" and an
// absolute path stay as they are (the key checks refuse "").
std::string FromWorkingDir(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);
  if (ec) return path;  // left relative: the key check refuses it
  return (cwd / path).lexically_normal().string();
}

// --camera's .oni file path (not a device or virtual-camera URI) from the working
// directory, as camera.uri's check tells them apart.
std::string CameraFromWorkingDir(const std::string& uri) {
  const bool oni = uri.size() >= 4 && uri.compare(uri.size() - 4, 4, ".oni") == 0;
  return oni && uri.find("://") == std::string::npos ? FromWorkingDir(uri) : uri;
}

// Every option, for "did you mean".
const std::vector<std::string_view>& OptionNames() {
  static const std::vector<std::string_view> names = {"--help",     "--version",      "--deterministic", "--stats",
                                                      "--config",   "--check-config", "--set",           "--camera",
                                                      "--database", "--runtime-dir",  "--target",        "--frames"};
  return names;
}

Status UnknownArgument(const std::string& a) {
  const std::string_view close = ClosestName(a.substr(0, a.find('=')), OptionNames());
  return Status::InvalidArgument("unknown argument '" + a + "'" +
                                 (close.empty() ? "" : " (did you mean '" + std::string(close) + "'?)") +
                                 " (see depthcapd --help)");
}

// --target TEXT: well formed, and not a target given before (by its name,
// PROFILE@HOST:PORT, so "H:P" and "depthcap@H:P" are the same target).
Status AddTarget(const std::string& text, CommandLine* line) {
  Result<TargetConfig> t = ParseTargetShortcut(text);
  DEPTHCAP_RETURN_IF_ERROR(t.status());
  for (const std::string& earlier : line->targets) {
    if (ParseTargetShortcut(earlier)->name == t->name) {
      return Status::InvalidArgument("--target " + text + ": " + t->name +
                                     " is given twice (two targets cannot share a name): give each target once");
    }
  }
  line->targets.push_back(text);
  return Status::Ok();
}

Status ParseFrames(const std::string& v, uint64_t* frames) {
  if (!ParseUnsigned(v, frames)) return Status::InvalidArgument("--frames: '" + v + "' is not a count");
  if (*frames == 0) return Status::InvalidArgument("--frames: at least 1, not 0; leave it out to run until stopped");
  return Status::Ok();
}

Status ParseOne(const std::vector<std::string>& args, size_t* i, CommandLine* line) {
  const std::string& a = args[*i];
  if (a == "--help" || a == "-h") {
    line->action = CommandLine::Action::kHelp;
    return Status::Ok();
  }
  if (a == "--version") {
    line->action = CommandLine::Action::kVersion;
    return Status::Ok();
  }
  if (a == "--deterministic") {
    line->deterministic = true;
    return Status::Ok();
  }
  if (a == "--stats") {
    line->stats = true;
    return Status::Ok();
  }
  Status error;
  std::string v;
  if (TakeValue(args, i, "--config", &v, &error)) {
    line->config_path = v;
    line->config_given = true;
  } else if (a == "--check-config" || a.rfind("--check-config=", 0) == 0) {
    line->action = CommandLine::Action::kCheckConfig;
    error = TakeCheckFile(args, i, line);
  } else if (TakeValue(args, i, "--set", &v, &error)) {
    if (error.ok()) error = CheckOverrideSyntax(v).WithContext("--set");  // a usage error; the value later
    line->overrides.push_back(v);
  } else if (TakeValue(args, i, "--camera", &v, &error)) {
    line->camera = CameraFromWorkingDir(v);
  } else if (TakeValue(args, i, "--database", &v, &error)) {
    line->database = FromWorkingDir(v);
  } else if (TakeValue(args, i, "--runtime-dir", &v, &error)) {
    line->runtime_dir = FromWorkingDir(v);
  } else if (TakeValue(args, i, "--target", &v, &error)) {
    if (error.ok()) error = AddTarget(v, line);  // checked here: a usage error
  } else if (TakeValue(args, i, "--frames", &v, &error)) {
    if (error.ok()) error = ParseFrames(v, &line->frames);
  } else {
    return UnknownArgument(a);
  }
  return error;
}

// `value` for `key` from the option `option`: "--camera: camera.uri must be ...".
Status Shortcut(DaemonConfig* config, const std::string& option, const std::string& key, const std::string& value) {
  const Status s = ApplyKeyValue(config, key, value);
  if (!s.ok()) return Status::InvalidArgument(option + ": " + s.message());
  return Status::Ok();
}

}  // namespace

Result<CommandLine> ParseCommandLine(const std::vector<std::string>& args) {
  CommandLine line;
  for (size_t i = 0; i < args.size(); ++i) {
    if (Status s = ParseOne(args, &i, &line); !s.ok()) return s;
  }
  DEPTHCAP_RETURN_IF_ERROR(SettleCheckPath(&line));
  return line;
}

Result<TargetConfig> ParseTargetShortcut(const std::string& text) {
  TargetConfig t;
  std::string rest = text;
  if (const size_t at = rest.find('@'); at != std::string::npos) {
    t.profile = rest.substr(0, at);
    rest = rest.substr(at + 1);
  }
  const size_t colon = rest.rfind(':');
  uint64_t port = 0;
  if (colon == std::string::npos || colon == 0 || !ParseUnsigned(rest.substr(colon + 1), &port) || t.profile.empty()) {
    return Status::InvalidArgument("--target: '" + text + "' is not profile@host:port (e.g. depthcap@127.0.0.1:9000)");
  }
  if (port == 0 || port > 65535) {
    return Status::InvalidArgument("--target: '" + text + "': the port must be between 1 and 65535, not " +
                                   rest.substr(colon + 1));
  }
  if (Status profile = osc::ParseProfile(t.profile).status(); !profile.ok()) {
    return Status::InvalidArgument("--target: '" + text + "': " + profile.message());
  }
  t.host = rest.substr(0, colon);
  t.port = static_cast<uint16_t>(port);
  t.name = t.profile + "@" + rest;
  return t;
}

Status ApplyConfigOptions(const CommandLine& line, DaemonConfig* config) {
  DaemonConfig c = *config;
  // As --set KEY=VALUE would set them, with the same checks, the option named.
  if (line.camera) DEPTHCAP_RETURN_IF_ERROR(Shortcut(&c, "--camera", "camera.uri", *line.camera));
  if (line.database) DEPTHCAP_RETURN_IF_ERROR(Shortcut(&c, "--database", "database.path", *line.database));
  if (line.runtime_dir)
    DEPTHCAP_RETURN_IF_ERROR(Shortcut(&c, "--runtime-dir", "database.runtime_dir", *line.runtime_dir));
  if (!line.targets.empty()) {
    c.targets.clear();
    for (const std::string& text : line.targets) {
      Result<TargetConfig> t = ParseTargetShortcut(text);
      if (!t.ok()) return t.status();
      c.targets.push_back(*t);
    }
  }
  for (const std::string& o : line.overrides) DEPTHCAP_RETURN_IF_ERROR(ApplyOverride(&c, o));
  *config = std::move(c);
  return Status::Ok();
}

Status ApplyCommandLine(const CommandLine& line, ServiceSettings* s) {
  if (line.deterministic) {
    for (const std::string& o : line.overrides) {
      const std::string key = o.substr(0, o.find('='));
      if (key.find("camera.realtime") != std::string::npos || key.find("camera.repeat") != std::string::npos) {
        return Status::InvalidArgument("--set " + o + ": --deterministic steps the recording once, without " +
                                       "camera.realtime or camera.repeat; leave one of them out");
      }
    }
    s->config.camera_realtime = false;  // .oni files stepped: each read is the next frame
    s->config.camera_repeat = false;
  }
  s->max_frames = line.frames;
  s->deterministic = line.deterministic;
  s->stats = line.stats;
  return Status::Ok();
}

std::string UsageText() {
  return "usage: depthcapd [options]\n"
         "  the depth-camera motion-capture daemon: camera -> pipeline -> OSC over UDP\n"
         "\n"
         "  --config FILE          TOML config (default /etc/depthcap/depthcap.toml; built-in\n"
         "                         defaults when that default file is absent)\n"
         "  --check-config [FILE]  check the config (FILE, the --config file, or the default)\n"
         "                         with the options given beside it, print each problem with\n"
         "                         its line, exit 0 or 1; the daemon is not started\n"
         "  --set SECTION.KEY=VAL  override one config value (repeatable; applied in order, after\n"
         "                         the config file and the shortcuts below, so --set target.0.KEY\n"
         "                         changes the first --target)\n"
         "  --camera URI           OpenNI2 URI: a device, an .oni file, depthcap-virtual://...\n"
         "  --database PATH        the motion database (SQLite)\n"
         "  --runtime-dir DIR      where database.identity is written (default /run/depthcapd)\n"
         "  --target PROFILE@HOST:PORT  send to this target (repeatable; replaces the config's;\n"
         "                         numbered from 0 for --set target.N.KEY=VAL)\n"
         "                         profiles: depthcap, osceleton, touchdesigner\n"
         "  --frames N             stop after N frames (at least 1)\n"
         "  --deterministic        stepped .oni replay: no drops, status by frame count, so the\n"
         "                         same recording gives the same OSC stream byte for byte\n"
         "  --stats                print latency (capture to send) and drop figures at exit\n"
         "  --help, --version\n"
         "\n"
         "signals: SIGHUP reloads the database (the old one stays if the new one fails),\n"
         "SIGTERM/SIGINT stop. Under systemd: Type=notify, READY=1, WATCHDOG=1, STATUS=.\n";
}

}  // namespace depthcap::daemon
