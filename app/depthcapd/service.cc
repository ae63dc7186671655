#include "app/depthcapd/service.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace depthcap::daemon {
namespace {

using Clock = std::chrono::steady_clock;

// Which live skeleton a database gives the pipeline and, for the log, how its joints
// sit against the database's skeletons (MatchingModel::live_bias): removed by the
// pose where the trunk's offset says the joints are defined otherwise
// (DefinesJointsOtherwise), else none is (DatabaseLiveBias).
std::string LiveSkeletonName(const MatchingModel& model) {
  const MotionDatabase& db = model.database();
  std::string name = db.joint_model.present() ? "joint model " + db.joint_model.sha256.substr(0, 16) + " inference " +
                                                    std::to_string(db.joint_model.inference)
                                              : "morphological";
  if (model.live_bias_frames() == 0) return name;
  size_t largest = 0;
  float largest_mm = -1;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 b = model.live_bias()[j];
    const float mm = std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z);
    if (mm > largest_mm) largest_mm = mm, largest = j;
  }
  const bool otherwise = DefinesJointsOtherwise(model.live_bias());
  char offset[200];
  std::snprintf(offset, sizeof offset,
                " (%s the stored skeletons: median offsets up to %.0f mm, %s, over %zu frames%s)",
                otherwise ? "joints defined otherwise than" : "joints defined as", static_cast<double>(largest_mm),
                std::string(JointName(static_cast<Joint>(largest))).c_str(), model.live_bias_frames(),
                otherwise ? ", removed from the live joints" : "");
  return name + offset;
}

int64_t Micros(Clock::duration d) { return std::chrono::duration_cast<std::chrono::microseconds>(d).count(); }
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

constexpr std::chrono::milliseconds kPollPeriod{50};  // longest wait for a frame per loop turn

// A load that failed because there is no file at `path` (not one that is unreadable
// or corrupt: those stay start-up failures).
bool DatabaseAbsent(const Status& load, const std::string& path) {
  std::error_code ec;
  return load.code() == StatusCode::kNotFound && !std::filesystem::exists(path, ec) && !ec;
}

}  // namespace

struct Service::Loop {
  std::unique_ptr<MultiPipeline> pipeline;
  std::shared_ptr<const MatchingModel> model;
  CaptureStatus camera;
  bool told_waiting = false;  // the camera's absence at start has been logged
  Clock::time_point start = Clock::now(), last_frame, last_ping, last_heartbeat, last_status_line, last_attempt;
  bool any_frame = false;
  uint64_t attempts_seen = 0;  // the capture's open attempts at last_attempt
  uint64_t frames_at_heartbeat = 0;
  double fps = 0;  // measured over the last heartbeat period
  int64_t first_capture_us = -1, last_capture_us = 0;
  std::string note;  // the last reload's outcome, for STATUS=
  MultiOutput last;
};

Service::Service(const ServiceSettings& settings, const PipelineOptions& pipeline, ServiceDeps deps)
    : settings_(settings),
      pipeline_options_(pipeline),
      deps_(std::move(deps)),
      loader_(deps_.load_model, deps_.reload ? deps_.reload : DatabaseOnlyReload(deps_.load_model)) {
  CaptureOptions c;
  c.reconnect_min_s = settings.config.reconnect_min_s;
  c.reconnect_max_s = settings.config.reconnect_max_s;
  c.deterministic = settings.deterministic;
  capture_ = std::make_unique<CaptureThread>(deps_.open_camera, c, &mailbox_);
}

Service::~Service() { capture_->Stop(); }

void Service::RequestStop() {
  stop_ = true;
  mailbox_.Poke();
}

void Service::RequestReload() {
  reload_ = true;
  mailbox_.Poke();
}

void Service::DeviceRemoved() { capture_->DeviceRemoved(); }
void Service::DeviceArrived() { capture_->DeviceArrived(); }

bool Service::Start(Loop* loop) {
  ModelResult model = loader_.Load();
  if (!model.ok() && DatabaseAbsent(model.status(), settings_.config.database_path)) {
    // A fresh appliance: the live skeleton now, a database on the next reload.
    loop->note =
        "no motion database at " + settings_.config.database_path + ": live skeleton only until a reload finds one";
    deps_.log(LogPriority::kWarning, loop->note + " (" + model.status().message() + ")");
    loop->pipeline = NewPipeline(nullptr);
    Ready(loop);
    return true;
  }
  if (!model.ok()) {
    deps_.log(LogPriority::kError, "cannot load the motion database: " + model.status().ToString());
    deps_.manager->Status("failed: cannot load the motion database: " + model.status().message());
    return false;
  }
  loop->model = *model;
  loop->pipeline = NewPipeline(loop->model);
  const MotionDatabase& db = loop->model->database();
  deps_.log(LogPriority::kNotice, "database " + settings_.config.database_path + ": identity " + db.identity + ", " +
                                      std::to_string(db.motions.size()) + " motions, " +
                                      std::to_string(db.frame_count()) + " frames, live skeleton " +
                                      LiveSkeletonName(*loop->model));
  if (Status s = WriteIdentityFile(settings_.config.runtime_dir, db.identity); !s.ok()) {
    deps_.log(LogPriority::kWarning, "cannot write the database identity: " + s.ToString());
  }
  Ready(loop);
  return true;
}

std::unique_ptr<MultiPipeline> Service::NewPipeline(std::shared_ptr<const MatchingModel> model) const {
  return std::make_unique<MultiPipeline>(pipeline_options_, settings_.config.max_users, std::move(model));
}

void Service::Ready(Loop* loop) {
  // Config, database (or its absence) and targets are up: the service is running,
  // whether or not the camera is there yet (STATUS= says which). The first open
  // attempt counts as one for the watchdog.
  loop->last_attempt = Clock::now();
  deps_.manager->Status(StatusLine(*loop));
  loop->last_status_line = Clock::now();
  deps_.manager->Ready();
  capture_->Start();
}

bool Service::Done() const {
  return stop_ || ended_ || (settings_.max_frames > 0 && figures_.frames >= settings_.max_frames);
}

int Service::Run() {
  Loop loop;
  if (!Start(&loop)) return 1;
  while (!Done()) Step(&loop);
  deps_.manager->Stopping();
  deps_.log(LogPriority::kNotice, "stopping after " + std::to_string(figures_.frames) + " frames");
  LeaveAll();  // receivers drop the user instead of keeping a frozen skeleton
  for (const std::string& line : send_log_.Flush(Clock::now())) deps_.log(LogPriority::kWarning, line);
  capture_->Stop();
  figures_.dropped = mailbox_.dropped();
  return 0;
}

void Service::Step(Loop* loop) {
  std::optional<CapturedFrame> item = mailbox_.Take(kPollPeriod);
  HandleCamera(loop, &item);
  if (reload_.exchange(false)) {
    if (loader_.Begin()) {
      deps_.manager->Reloading();
      deps_.log(LogPriority::kNotice, "reloading the configuration and the motion database");
    } else {
      deps_.log(LogPriority::kWarning, "reload asked while one is running: ignored");
    }
  }
  HandleReload(loop);
  if (item && !Done())
    HandleFrame(loop, std::move(*item));  // (a lost camera's last frames may have reached max_frames)
  FeedWatchdog(loop);
  if (!settings_.deterministic) Heartbeat(loop, false);
  const Clock::time_point now = Clock::now();
  if (now - loop->last_status_line >= std::chrono::seconds(1)) {
    deps_.manager->Status(StatusLine(*loop));
    loop->last_status_line = now;
  }
  for (const std::string& line : send_log_.Due(now)) deps_.log(LogPriority::kWarning, line);
}

void Service::HandleCamera(Loop* loop, std::optional<CapturedFrame>* item) {
  for (const CaptureStatus& s : capture_->TakeChanges()) {
    if (s.state == CameraState::kReconnecting || s.state == CameraState::kEnded) FramesBefore(loop, s.frames, item);
    CameraChanged(loop, s);
  }
}

void Service::FramesBefore(Loop* loop, uint64_t sequence, std::optional<CapturedFrame>* item) {
  // The frames the camera delivered before it was lost go out before the leave
  // events: `item` and the one the mailbox may hold (its one slot). A frame of the
  // reopened camera (a quick loss and return) stays in `item`, for after the change.
  if (!*item) *item = mailbox_.Take(std::chrono::milliseconds(0));
  while (*item && (*item)->sequence <= sequence && !Done()) {
    HandleFrame(loop, std::move(**item));
    *item = mailbox_.Take(std::chrono::milliseconds(0));
  }
}

void Service::CameraChanged(Loop* loop, const CaptureStatus& s) {
  const CameraState before = loop->camera.state;
  loop->camera = s;
  switch (s.state) {
    case CameraState::kStreaming:
      deps_.log(LogPriority::kNotice,
                (before == CameraState::kReconnecting ? "camera back: " : "camera open: ") + s.detail);
      if (before != CameraState::kReconnecting && pipeline_options_.background.learn_frames > 0) {
        deps_.log(LogPriority::kNotice, "learning the empty room from the first " +
                                            std::to_string(pipeline_options_.background.learn_frames) +
                                            " frames: nobody is seen until then; keep the view clear");
      }
      break;
    case CameraState::kReconnecting:
      deps_.log(LogPriority::kWarning, "camera lost: " + s.detail + "; reconnecting");
      CameraLost(loop);
      break;
    case CameraState::kStarting:
      // Once at full volume; a retry that fails differently only at info level.
      if (!loop->told_waiting) {
        char retry[160];
        std::snprintf(retry, sizeof retry, "retrying after %g s, doubling up to %g s, and when a USB camera arrives",
                      settings_.config.reconnect_min_s, settings_.config.reconnect_max_s);
        deps_.log(LogPriority::kWarning, "waiting for camera " + CameraName() + ": " + s.detail + "; " + retry);
        loop->told_waiting = true;
      } else {
        deps_.log(LogPriority::kInfo, "camera still not available: " + s.detail);
      }
      break;
    case CameraState::kEnded:
      deps_.log(LogPriority::kNotice, "camera: " + s.detail + " (camera.repeat = false): stopping");
      ended_ = true;
      break;
    case CameraState::kStopped: break;
  }
  // Receivers hear about a lost camera at once, not at the next heartbeat (not in
  // deterministic replay, where the stream must not depend on thread timing).
  if (!settings_.deterministic && s.state != CameraState::kStopped)
    SendStatus(loop, Seconds(Clock::now() - loop->start));
  deps_.manager->Status(StatusLine(*loop));
  loop->last_status_line = Clock::now();
}

void Service::CameraLost(Loop* loop) {
  LeaveAll();
  // The frames after the outage do not continue the ones before it: presence, the
  // matcher's window and the smoothing start again, so a user still there enters
  // anew, under a new id (and receivers hear the enter event) once the camera is back.
  loop->pipeline->Reset();
  loop->last = MultiOutput{};
}

void Service::LeaveAll() {
  for (const std::unique_ptr<OutputTarget>& t : deps_.targets) CountSend(*t, t->SendLeaveAll());
}

void Service::CountSend(const OutputTarget& target, const Status& s) {
  if (s.ok()) return;
  ++figures_.send_errors;
  const std::string line = send_log_.Failed(target.name(), s, Clock::now());
  if (!line.empty()) deps_.log(LogPriority::kWarning, line);
}

void Service::HandleReload(Loop* loop) {
  std::optional<ReloadResult> r = loader_.Poll();
  if (!r) return;
  if (r->ok()) {
    ApplySettings(&r->value());
    loop->model = (*r)->model;
    loop->pipeline->SetModel(loop->model);
    ++figures_.reloads;
    const MotionDatabase& db = loop->model->database();
    loop->note = "reloaded " + db.identity;
    deps_.log(LogPriority::kNotice, "database reloaded: " + db.path + ", identity " + db.identity + ", " +
                                        std::to_string(db.motions.size()) + " motions, live skeleton " +
                                        LiveSkeletonName(*loop->model));
    if (Status s = WriteIdentityFile(settings_.config.runtime_dir, db.identity); !s.ok()) {
      deps_.log(LogPriority::kWarning, "cannot write the database identity: " + s.ToString());
    }
  } else {
    ++figures_.reload_failures;
    const std::string kept = loop->model ? loop->model->identity() : "none (live skeleton only)";
    if (IsConfigRefused(r->status())) {
      const std::string why = ConfigRefusedReason(r->status());
      loop->note = "configuration refused, kept the running one: " + why;
      // "database reload failed" kept in the line: tools/soak and journal searches match it.
      const std::string kept_text = "(database reload failed, keeping identity " + kept + ")";
      deps_.log(LogPriority::kError, "configuration refused, the running one is kept " + kept_text + ": " + why);
    } else {
      loop->note = "reload failed, kept " + kept + ": " + r->status().message();
      deps_.log(LogPriority::kError,
                "database reload failed, keeping identity " + kept + ": " + r->status().ToString());
    }
  }
  deps_.manager->Ready();
  deps_.manager->Status(StatusLine(*loop));
}

namespace {

// The settings a reload does not apply (the camera runs on; the pipeline keeps its
// window), by name, "" when none changed.
std::string NeedRestart(const DaemonConfig& a, const DaemonConfig& b) {
  std::string out;
  auto note = [&out](bool changed, const char* name) {
    if (changed) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  note(a.camera_uri != b.camera_uri || a.camera_realtime != b.camera_realtime || a.camera_repeat != b.camera_repeat ||
           a.camera_timeout_ms != b.camera_timeout_ms || a.reconnect_min_s != b.reconnect_min_s ||
           a.reconnect_max_s != b.reconnect_max_s || a.learn_room_frames != b.learn_room_frames,
       "camera");
  note(a.runtime_dir != b.runtime_dir, "database.runtime_dir");
  note(a.window != b.window || a.shortlist != b.shortlist || a.max_cost != b.max_cost ||
           a.right_handed != b.right_handed || a.max_users != b.max_users,
       "matching");
  return out;
}

}  // namespace

void Service::ApplySettings(Reloaded* r) {
  if (!r->has_settings) return;
  const std::string restart = NeedRestart(settings_.config, r->settings.config);
  if (!restart.empty()) deps_.log(LogPriority::kNotice, "config: changes to " + restart + " apply at the next start");
  ApplyLogLevel(r->settings.config.log_level);
  settings_.config.heartbeat_hz = r->settings.config.heartbeat_hz;
  settings_.config.database_path = r->settings.config.database_path;
  settings_.config.features = r->settings.config.features;
  if (!r->targets.empty() && r->settings.config.targets != settings_.config.targets) {
    LeaveAll();                             // the new targets announce the user again with its next frame
    deps_.targets = std::move(r->targets);  // the old sockets close here
    settings_.config.targets = r->settings.config.targets;
    deps_.log(LogPriority::kNotice, "config: now sending to " + std::to_string(deps_.targets.size()) + " targets");
  }
}

void Service::ApplyLogLevel(const std::string& level) {
  if (level == settings_.config.log_level) return;
  if (!deps_.set_log_level) {
    deps_.log(LogPriority::kNotice, "config: changes to log.level apply at the next start");
    return;
  }
  // Said at the more verbose of the two levels, so it shows either way.
  static const std::vector<std::string> kLevels = {"error", "warning", "notice", "info", "debug"};
  const auto rank = [](const std::string& name) { return std::find(kLevels.begin(), kLevels.end(), name); };
  const std::string line = "config: log.level is now " + level + " (was " + settings_.config.log_level + ")";
  const bool quieter = rank(level) < rank(settings_.config.log_level);
  if (quieter) deps_.log(LogPriority::kNotice, line);
  deps_.set_log_level(level);
  if (!quieter) deps_.log(LogPriority::kNotice, line);
  settings_.config.log_level = level;
}

void Service::HandleFrame(Loop* loop, CapturedFrame item) {
  const Clock::time_point taken = Clock::now();
  loop->any_frame = true;
  loop->last_frame = taken;
  if (loop->first_capture_us < 0) loop->first_capture_us = item.frame.capture_time_us;
  loop->last_capture_us = item.frame.capture_time_us;
  MultiOutput out = loop->pipeline->Process(item.frame);
  const Clock::time_point processed = Clock::now();
  SendToTargets(out);
  const Clock::time_point sent = Clock::now();
  ++figures_.frames;
  figures_.capture_to_send.Add(Micros(sent - item.arrived));
  figures_.mailbox_wait.Add(Micros(taken - item.arrived));
  figures_.pipeline.Add(Micros(processed - taken));
  loop->last = std::move(out);
  if (settings_.deterministic) Heartbeat(loop, true);
}

void Service::SendToTargets(const MultiOutput& out) {
  std::vector<UserOutput> frame;  // the users to send, by id (out.users' order)
  for (const UserOutput& u : out.users) {
    if (u.frame.user_present && u.frame.has_skeleton) frame.push_back(u);
  }
  // Events of one kind, by id; the first failure stops this target's sends of the frame.
  auto events = [&out](OutputTarget& t, PresenceChange change, Status* s) {
    for (const UserOutput& u : out.users) {
      if (s->ok() && u.frame.change == change) *s = t.SendEvent(u.user_id, change);
    }
  };
  for (const std::unique_ptr<OutputTarget>& t : deps_.targets) {
    Status s;
    events(*t, PresenceChange::kEntered, &s);
    if (s.ok() && !frame.empty()) s = t->SendFrame(frame);
    events(*t, PresenceChange::kLeft, &s);
    CountSend(*t, s);
  }
  figures_.sent_frames += !frame.empty();
  figures_.dropped_detections += out.dropped;
}

void Service::Heartbeat(Loop* loop, bool by_frame) {
  const double hz = settings_.config.heartbeat_hz;
  if (!(hz > 0)) return;
  if (by_frame) {
    const double fps = loop->camera.fps > 0 ? loop->camera.fps : 30.0;
    const uint64_t period = static_cast<uint64_t>(std::max(1.0, std::round(fps / hz)));
    if ((figures_.frames - 1) % period != 0) return;
    loop->fps = fps;
    SendStatus(loop, static_cast<double>(loop->last_capture_us - loop->first_capture_us) / 1e6);
    return;
  }
  const Clock::time_point now = Clock::now();
  const double elapsed = Seconds(now - loop->last_heartbeat);
  if (elapsed < 1.0 / hz) return;
  if (loop->last_heartbeat != Clock::time_point{}) {
    loop->fps = static_cast<double>(figures_.frames - loop->frames_at_heartbeat) / elapsed;
  }
  loop->frames_at_heartbeat = figures_.frames;
  loop->last_heartbeat = now;
  SendStatus(loop, Seconds(now - loop->start));
}

void Service::SendStatus(Loop* loop, double uptime_s) {
  StatusReport r;
  r.fps = loop->fps;
  // In replay, a status sent after a frame was sent by a streaming camera by
  // definition (the capture thread may already have reached the file's end).
  r.camera_state =
      settings_.deterministic ? CameraStateName(CameraState::kStreaming) : CameraStateName(loop->camera.state);
  r.database_identity = loop->model ? loop->model->identity() : "";
  r.frames = figures_.frames;
  r.dropped_frames = mailbox_.dropped();
  r.uptime_s = uptime_s;
  r.send_errors = figures_.send_errors;
  r.users = loop->last.present_users();
  r.dropped_detections = figures_.dropped_detections;
  for (const std::unique_ptr<OutputTarget>& t : deps_.targets) CountSend(*t, t->SendStatus(r));
}

bool Service::Retrying(Loop* loop, Clock::time_point now) const {
  const CaptureStatus c = capture_->status();
  if (c.attempts != loop->attempts_seen) {
    loop->attempts_seen = c.attempts;
    loop->last_attempt = now;
  }
  if (c.state != CameraState::kReconnecting && c.state != CameraState::kStarting) return false;
  const DaemonConfig& config = settings_.config;
  const auto window = std::chrono::duration<double>(config.reconnect_max_s + config.camera_timeout_ms / 1000.0 + 5.0);
  return now - loop->last_attempt <= window;
}

void Service::FeedWatchdog(Loop* loop) {
  const std::chrono::microseconds period = deps_.manager->WatchdogInterval();
  if (period.count() <= 0) return;
  const Clock::time_point now = Clock::now();
  const bool flowing = loop->any_frame && now - loop->last_frame <= period / 2;
  if (!(flowing || Retrying(loop, now)) || now - loop->last_ping < period / 4) return;
  deps_.manager->Watchdog();
  loop->last_ping = now;
}

std::string Service::CameraName() const {
  return settings_.config.camera_uri.empty() ? "(the first OpenNI2 device)" : "(" + settings_.config.camera_uri + ")";
}

std::string Service::StatusLine(const Loop& loop) const {
  if (loop.camera.state == CameraState::kStarting) {
    // Not opened yet: no frames, no user to speak of.
    const std::string reason = loop.camera.detail.empty() ? "opening" : loop.camera.detail;
    return "waiting for camera " + CameraName() + ": " + reason + "; database " +
           (loop.model ? loop.model->identity() : "-") + (loop.note.empty() ? "" : "; ") + loop.note;
  }
  char buf[512];
  std::string user;
  for (const UserOutput& u : loop.last.users) {
    if (!u.frame.user_present) continue;
    user += user.empty() ? "" : ", ";
    const PipelineOutput& o = u.frame;
    if (o.matched) {
      char m[160];
      std::snprintf(m, sizeof m, "%s %.0f%% (confidence %.2f)", o.motion_name.c_str(), 100.0 * o.progress,
                    static_cast<double>(o.match_confidence));
      user += m;
    } else {
      user += "no motion matched";
    }
  }
  // One user: "user: squat 40% (confidence 0.80)"; more: "3 users: squat 40% (...), ...".
  const size_t users = loop.last.present_users();
  if (users == 0) {
    user = "no user";
  } else {
    user = (users == 1 ? std::string("user: ") : std::to_string(users) + " users: ") + user;
  }
  std::snprintf(buf, sizeof buf, "camera %s: %s; %.1f fps, %llu frames, %llu dropped; %s; database %s%s%s",
                CameraStateName(loop.camera.state), loop.camera.detail.c_str(), loop.fps,
                static_cast<unsigned long long>(figures_.frames), static_cast<unsigned long long>(mailbox_.dropped()),
                user.c_str(), loop.model ? loop.model->identity().c_str() : "-", loop.note.empty() ? "" : "; ",
                loop.note.c_str());
  return buf;
}

}  // namespace depthcap::daemon
