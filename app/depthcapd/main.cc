// depthcapd: the appliance daemon. Parses the command line and the config, wires the
// camera, the database, the OSC targets, systemd and the signals to the Service, and
// runs it (service.h). docs/daemon.md describes the threads and the policies.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "app/depthcapd/openni_source.h"
#include "app/depthcapd/options.h"
#include "app/depthcapd/pipeline_settings.h"
#include "app/depthcapd/service.h"
#include "app/depthcapd/wiring.h"
#include "platform/usb/hotplug.h"

namespace depthcap::daemon {
namespace {

FrameSourceOptions CameraOptions(const ServiceSettings& s) {
  FrameSourceOptions o;
  o.playback = s.config.camera_realtime ? OniPlayback::kRealTime : OniPlayback::kStepped;
  o.repeat = s.config.camera_repeat;
  o.timeout_ms = s.config.camera_timeout_ms;
  return o;
}

// Where the settings came from, for a start-up error: "config FILE" (with the
// command line's options when there are any), or "the command line".
std::string ConfigSource(const CommandLine& line) {
  std::error_code ec;
  const bool file = line.config_given || std::filesystem::exists(line.config_path, ec);
  const bool options =
      line.camera || line.database || line.runtime_dir || !line.targets.empty() || !line.overrides.empty();
  if (!file) return options ? "the command line" : "the built-in defaults";
  return "config " + line.config_path + (options ? " and the command line" : "");
}

// SIGHUP: the config read again (with the same command line on top), then the
// database it names; the targets are rebuilt from it (the service keeps its own when
// they did not change). There is always a target: the default config has one, and the
// config checks (parse, overrides) refuse an empty list.
ReloadFn ConfigAndDatabaseReload(const CommandLine& line) {
  return [line]() -> ReloadResult {
    Result<ServiceSettings> settings = LoadSettings(line);
    if (!settings.ok()) return ConfigRefused(settings.status());
    if (Status s = ApplyCommandLine(line, &*settings); !s.ok()) return ConfigRefused(s);
    if (Status s = CheckSettings(*settings); !s.ok()) return ConfigRefused(s);
    Result<ModelOptions> model_options = ModelOptionsFrom(*settings);
    if (!model_options.ok()) return ConfigRefused(model_options.status());
    ModelResult model = DatabaseModelLoader(settings->config.database_path, *model_options)();
    if (!model.ok()) return model.status();
    Result<std::vector<std::unique_ptr<OutputTarget>>> targets = MakeTargets(settings->config.targets);
    if (!targets.ok()) return ConfigRefused(targets.status());
    Reloaded r;
    r.model = *model;
    r.has_settings = true;
    r.settings = std::move(*settings);
    r.targets = std::move(*targets);
    return r;
  };
}

void PrintStats(const ServiceSettings& s, const ServiceFigures& f) {
  std::printf("depthcapd stats: frames %llu, sent %llu, dropped %llu, send errors %llu, reloads %llu (%llu failed)\n",
              static_cast<unsigned long long>(f.frames), static_cast<unsigned long long>(f.sent_frames),
              static_cast<unsigned long long>(f.dropped), static_cast<unsigned long long>(f.send_errors),
              static_cast<unsigned long long>(f.reloads), static_cast<unsigned long long>(f.reload_failures));
  std::printf("latency capture-to-send: %s\n", f.capture_to_send.Summary().c_str());
  std::printf("latency mailbox wait:    %s\n", f.mailbox_wait.Summary().c_str());
  std::printf("latency pipeline:        %s\n", f.pipeline.Summary().c_str());
  std::printf("mode: %s\n", s.deterministic ? "deterministic (stepped, no drops)" : "live (newest frame wins)");
}

int Run(const CommandLine& line) {
  SignalWatcher signals;  // first: blocks the signals before any thread starts
  Result<ServiceSettings> loaded = LoadSettings(line);
  if (!loaded.ok()) {
    std::fprintf(stderr, "depthcapd: %s\n", loaded.status().ToString().c_str());
    return 1;
  }
  ServiceSettings settings = *loaded;
  if (Status s = ApplyCommandLine(line, &settings); !s.ok()) {
    std::fprintf(stderr, "depthcapd: %s\n", s.ToString().c_str());
    return 2;
  }
  std::function<void(const std::string&)> set_log_level;
  const LogFn log = MakeLogger(settings.config.log_level, &set_log_level);
  if (Status s = CheckSettings(settings); !s.ok()) {
    log(LogPriority::kError, s.WithContext(ConfigSource(line)).ToString());
    return 1;
  }
  Result<ModelOptions> model_options = ModelOptionsFrom(settings);
  Result<std::vector<std::unique_ptr<OutputTarget>>> targets = MakeTargets(settings.config.targets);
  if (!model_options.ok() || !targets.ok()) {
    const Status failed = model_options.ok() ? targets.status() : model_options.status();
    log(LogPriority::kError, failed.WithContext(ConfigSource(line)).ToString());
    return 1;
  }
  const std::unique_ptr<ServiceManager> manager = MakeServiceManager();
  ServiceDeps deps;
  deps.open_camera = OpenNiOpener(settings.config.camera_uri, CameraOptions(settings));
  deps.load_model = DatabaseModelLoader(settings.config.database_path, *model_options);
  deps.reload = ConfigAndDatabaseReload(line);
  deps.targets = std::move(*targets);
  deps.manager = manager.get();
  deps.log = log;
  deps.set_log_level = set_log_level;
  Service service(settings, PipelineOptionsFrom(settings), std::move(deps));
  UsbHotplug hotplug;
  const Status watching = hotplug.Start([&](const UsbCameraEvent& e) {
    log(LogPriority::kNotice, "USB camera " + e.description + (e.arrived ? " arrived" : " removed"));
    e.arrived ? service.DeviceArrived() : service.DeviceRemoved();
  });
  log(watching.ok() ? LogPriority::kInfo : LogPriority::kNotice,
      watching.ok() ? "watching USB for Kinect v1 / Xtion hot-plug" : watching.message());
  signals.Watch([&] { service.RequestStop(); }, [&] { service.RequestReload(); });
  const int rc = service.Run();
  hotplug.Stop();
  if (settings.stats) PrintStats(settings, service.figures());
  return rc;
}

}  // namespace
}  // namespace depthcap::daemon

int main(int argc, char** argv) {
  using depthcap::daemon::CommandLine;
  // The per-frame stages run on the pipeline thread alone (as in depthcap): OpenCV's
  // worker pool adds nothing at these image sizes and would compete with capture.
  cv::setNumThreads(0);
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    depthcap::Result<CommandLine> line = depthcap::daemon::ParseCommandLine(args);
    if (!line.ok()) {
      std::fprintf(stderr, "depthcapd: %s\n", line.status().message().c_str());
      return 2;
    }
    switch (line->action) {
      case CommandLine::Action::kHelp: std::fputs(depthcap::daemon::UsageText().c_str(), stdout); return 0;
      case CommandLine::Action::kVersion: std::printf("depthcapd %s\n", DEPTHCAP_VERSION); return 0;
      case CommandLine::Action::kCheckConfig: return depthcap::daemon::CheckConfig(*line);
      case CommandLine::Action::kRun: break;
    }
    return depthcap::daemon::Run(*line);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "depthcapd: fatal: %s\n", e.what());
    return 1;
  }
}
