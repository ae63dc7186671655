// The daemon's wiring: the config (lib/config), OSC encoding (lib/osc) over UDP
// (platform/net), systemd's notify protocol, journald logging and signals
// (platform/systemd).
#include "app/depthcapd/wiring.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/depthcapd/pipeline_settings.h"
#include "lib/config/daemon_config.h"
#include "lib/config/did_you_mean.h"
#include "lib/osc/messages.h"
#include "lib/performer/motion.h"
#include "platform/net/udp_sender.h"
#include "platform/systemd/log.h"
#include "platform/systemd/notify.h"
#include "platform/systemd/signals.h"
#include "platform/virtualcam/uri.h"

namespace depthcap::daemon {
namespace {

osc::UserFrame UserOf(int user_id, const PipelineOutput& f) {
  osc::UserFrame u;
  u.user_id = user_id;
  u.skeleton = f.skeleton;
  u.matched = f.matched;
  u.motion_name = f.motion_name;
  u.action = f.action;
  u.progress = f.progress;
  u.match_cost = f.match_cost;
  u.match_confidence = f.match_confidence;
  return u;
}

class OscTarget : public OutputTarget {
 public:
  OscTarget(std::string name, const osc::TargetFormat& format, UdpSender sender)
      : name_(std::move(name)), encoder_(format), sender_(std::move(sender)) {}
  std::string name() const override { return name_; }
  Status SendFrame(const std::vector<UserOutput>& users) override {
    osc::FrameMessage m;
    m.frame_number = users.front().frame.frame_number;
    m.capture_time_us = users.front().frame.capture_time_us;
    for (const UserOutput& u : users) m.users.push_back(UserOf(u.user_id, u.frame));
    return SendAll(encoder_.EncodeFrame(m));
  }
  Status SendEvent(int user_id, PresenceChange c) override {
    return SendAll(
        encoder_.EncodeEvent(user_id, c == PresenceChange::kEntered ? osc::UserEvent::kEnter : osc::UserEvent::kLeave));
  }
  Status SendLeaveAll() override { return SendAll(encoder_.EncodeLeaveAll()); }
  Status SendStatus(const StatusReport& r) override {
    osc::StatusMessage s;
    s.fps = r.fps;
    s.camera_state = r.camera_state;
    s.database_identity = r.database_identity;
    s.frames = r.frames;
    s.dropped_frames = r.dropped_frames;
    s.uptime_s = r.uptime_s;
    s.send_errors = r.send_errors;
    s.users = r.users;
    s.dropped_detections = r.dropped_detections;
    return SendAll(encoder_.EncodeStatus(s));
  }

 private:
  Status SendAll(const std::vector<osc::Datagram>& datagrams) {
    Status first;
    for (const osc::Datagram& d : datagrams) {
      Status s = sender_.Send(d);
      if (!s.ok() && first.ok()) first = s;
    }
    return first;
  }
  std::string name_;
  osc::Encoder encoder_;
  UdpSender sender_;
};

class NotifyManager : public ServiceManager {
 public:
  void Ready() override { (void)notifier_.Ready(); }
  void Status(const std::string& text) override { (void)notifier_.Status(text); }
  void Watchdog() override { (void)notifier_.Watchdog(); }
  void Stopping() override { (void)notifier_.Stopping(); }
  void Reloading() override { (void)notifier_.Reloading(); }
  std::chrono::microseconds WatchdogInterval() const override { return Notifier::WatchdogInterval(); }

 private:
  Notifier notifier_;
};

}  // namespace

Result<ServiceSettings> LoadSettings(const CommandLine& line) {
  ServiceSettings settings;
  DaemonConfig& config = settings.config;
  std::error_code ec;
  if (line.config_given || std::filesystem::exists(line.config_path, ec)) {
    std::vector<ConfigDiagnostic> diagnostics;
    Result<DaemonConfig> loaded = LoadDaemonConfig(line.config_path, &diagnostics);
    if (!loaded.ok()) return loaded.status();  // its message holds every diagnostic
    config = std::move(*loaded);
  }
  DEPTHCAP_RETURN_IF_ERROR(ApplyConfigOptions(line, &config));  // shortcuts, then --set
  return settings;
}

int CheckConfig(const CommandLine& line) {
  std::error_code ec;
  if (!line.config_given && !std::filesystem::exists(line.config_path, ec)) {
    std::printf("%s: no such file: depthcapd starts with the built-in defaults\n", line.config_path.c_str());
  }
  Result<ServiceSettings> settings = LoadSettings(line);  // the file's diagnostics, one per line
  Status checked = settings.status();
  if (checked.ok()) checked = ApplyCommandLine(line, &*settings);
  if (checked.ok()) checked = CheckSettings(*settings);
  if (!checked.ok()) {
    std::fprintf(
        stderr, "%s\n",
        checked.code() == StatusCode::kInvalidArgument ? checked.message().c_str() : checked.ToString().c_str());
    return 1;
  }
  const size_t targets = settings->config.targets.size();
  const bool options =
      line.camera || line.database || line.runtime_dir || !line.targets.empty() || !line.overrides.empty();
  std::printf("%s: ok (%zu target%s%s)\n", line.config_path.c_str(), targets, targets == 1 ? "" : "s",
              options ? ", with the command line's options" : "");
  return 0;
}

namespace {

// A synthetic performer's motion= that is not a built-in motion, "" when it is.
std::string UnknownMotion(const std::string& motion) {
  const std::vector<std::string>& names = MotionNames();
  if (std::find(names.begin(), names.end(), motion) != names.end()) return "";
  std::vector<std::string_view> views(names.begin(), names.end());
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  const std::string_view close = ClosestName(motion, views);
  return "unknown motion '" + motion + "'" + (close.empty() ? "" : " (did you mean '" + std::string(close) + "'?)") +
         "; the motions are " + known;
}

}  // namespace

Status CheckCameraUri(const std::string& uri) {
  if (!virtualcam::IsVirtualCameraUri(uri)) return Status::Ok();
  Result<virtualcam::VirtualCameraSpec> spec = virtualcam::ParseVirtualCameraUri(uri);
  if (!spec.ok()) return Status::InvalidArgument("camera.uri: " + spec.status().message());
  if (spec->kind == virtualcam::SourceKind::kSynthetic) {
    if (const std::string problem = UnknownMotion(spec->motion); !problem.empty()) {
      return Status::InvalidArgument("camera.uri: " + uri + ": " + problem);
    }
  }
  return Status::Ok();
}

Status CheckSettings(const ServiceSettings& settings) {
  DEPTHCAP_RETURN_IF_ERROR(CheckCameraUri(settings.config.camera_uri));
  return ModelOptionsFrom(settings).status();
}

Result<std::vector<std::unique_ptr<OutputTarget>>> MakeTargets(const std::vector<TargetConfig>& targets) {
  std::vector<std::unique_ptr<OutputTarget>> out;
  for (const TargetConfig& t : targets) {
    Result<osc::Profile> profile = osc::ParseProfile(t.profile);
    if (!profile.ok()) return profile.status().WithContext("target " + t.name);
    osc::TargetFormat format;
    format.profile = *profile;
    format.units = osc::DefaultUnits(*profile);
    if (!t.units.empty()) {
      Result<osc::Units> units = osc::ParseUnits(t.units);
      if (!units.ok()) return units.status().WithContext("target " + t.name);
      format.units = *units;
    }
    format.mirror = t.mirror;
    format.joints = t.joints;
    format.heartbeat = t.heartbeat;
    format.max_datagram_bytes = static_cast<size_t>(t.max_datagram);
    format.bundles = t.bundles;
    UdpOptions options;
    options.multicast_ttl = t.multicast_ttl;
    options.multicast_interface = t.multicast_interface;
    Result<UdpSender> sender = UdpSender::Open(t.host, t.port, options);
    if (!sender.ok()) return sender.status().WithContext("target " + t.name);
    out.push_back(std::make_unique<OscTarget>(t.name, format, std::move(*sender)));
  }
  return out;
}

std::unique_ptr<ServiceManager> MakeServiceManager() { return std::make_unique<NotifyManager>(); }

LogFn MakeLogger(const std::string& level, std::function<void(const std::string&)>* set_level) {
  auto logger = std::make_shared<Logger>("depthcapd");
  LogLevel l = LogLevel::kInfo;
  if (LogLevelFromName(level, &l)) logger->SetLevel(l);
  if (set_level != nullptr) {
    *set_level = [logger](const std::string& name) {
      LogLevel named = LogLevel::kInfo;
      if (LogLevelFromName(name, &named)) logger->SetLevel(named);
    };
  }
  return [logger](LogPriority p, const std::string& text) { logger->Log(static_cast<LogLevel>(p), text); };
}

struct SignalWatcher::Impl {
  std::unique_ptr<SignalSet> set;
  std::atomic<bool> done{false};
  std::thread thread;
};

SignalWatcher::SignalWatcher() : impl_(std::make_unique<Impl>()) {
  IgnoreBrokenPipe();
  Result<std::unique_ptr<SignalSet>> set = SignalSet::Create();
  if (set.ok()) {
    impl_->set = std::move(*set);
  } else {
    std::fprintf(stderr, "depthcapd: signals: %s\n", set.status().ToString().c_str());
  }
}

SignalWatcher::~SignalWatcher() {
  impl_->done = true;
  if (impl_->thread.joinable()) impl_->thread.join();
}

void SignalWatcher::Watch(std::function<void()> on_stop, std::function<void()> on_reload) {
  if (!impl_->set) return;
  impl_->thread = std::thread([impl = impl_.get(), on_stop, on_reload] {
    while (!impl->done) {
      const std::optional<int> signo = impl->set->Wait(200);
      if (!signo) continue;
      if (*signo == SIGHUP) {
        on_reload();
      } else {
        on_stop();
      }
    }
  });
}

}  // namespace depthcap::daemon
