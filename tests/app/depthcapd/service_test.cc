// The service loop with a fake camera, fake targets and a recording service manager:
// READY before the camera opened (and while it is absent), frames in order, reload (success and failure), the
// watchdog only while frames flow, a clean stop.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include <cstdlib>
#include "app/depthcapd/service.h"
#include "lib/enroll/performer_source.h"
#include "tests/app/depthcapd/fake_source.h"
#include "tests/support/live_pipeline.h"

using namespace depthcap;
using namespace depthcap::daemon;
using namespace std::chrono_literals;

namespace {

struct Events {
  std::mutex mutex;
  std::vector<std::string> list;  // "READY", "WATCHDOG", "STATUS=...", "FRAME n", ...
  void Add(std::string e) {
    std::lock_guard<std::mutex> lock(mutex);
    list.push_back(std::move(e));
  }
  std::vector<std::string> Copy() {
    std::lock_guard<std::mutex> lock(mutex);
    return list;
  }
  size_t Count(const std::string& prefix) {
    size_t n = 0;
    for (const std::string& e : Copy()) n += e.rfind(prefix, 0) == 0;
    return n;
  }
};

class RecordingManager : public ServiceManager {
 public:
  RecordingManager(Events* e, std::chrono::microseconds watchdog) : e_(e), watchdog_(watchdog) {}
  void Ready() override { e_->Add("READY"); }
  void Status(const std::string& text) override { e_->Add("STATUS=" + text); }
  void Watchdog() override { e_->Add("WATCHDOG"); }
  void Stopping() override { e_->Add("STOPPING"); }
  void Reloading() override { e_->Add("RELOADING"); }
  std::chrono::microseconds WatchdogInterval() const override { return watchdog_; }

 private:
  Events* e_;
  std::chrono::microseconds watchdog_;
};

class RecordingTarget : public OutputTarget {
 public:
  // `entered`, when given, receives the id of every user entering.
  explicit RecordingTarget(Events* e, std::string tag = "", std::vector<int>* entered = nullptr)
      : e_(e), tag_(std::move(tag)), entered_(entered) {}
  std::string name() const override { return "recorder"; }
  depthcap::Status SendFrame(const std::vector<UserOutput>& users) override {
    REQUIRE(users.size() == 1);  // one person in these tests' frames
    CHECK(users[0].user_id >= 1);
    e_->Add(tag_ + "FRAME " + std::to_string(users[0].frame.frame_number));
    announced_ = true;
    return depthcap::Status::Ok();
  }
  depthcap::Status SendEvent(int id, PresenceChange c) override {
    e_->Add(c == PresenceChange::kEntered ? "ENTER" : "LEAVE");
    if (entered_ != nullptr && c == PresenceChange::kEntered) entered_->push_back(id);
    announced_ = c == PresenceChange::kEntered;
    return depthcap::Status::Ok();
  }
  // As the OSC encoder: a leave only for a user announced and not yet gone.
  depthcap::Status SendLeaveAll() override {
    if (announced_) e_->Add(tag_ + "LEAVEALL");
    announced_ = false;
    return depthcap::Status::Ok();
  }
  depthcap::Status SendStatus(const StatusReport& r) override {
    e_->Add("OSCSTATUS " + r.camera_state + " " + r.database_identity + " errors " + std::to_string(r.send_errors));
    return depthcap::Status::Ok();
  }

 private:
  Events* e_;
  std::string tag_;
  std::vector<int>* entered_;
  bool announced_ = false;
};

// Everything sent, in order: "ENTER id", "FRAME" (the users' outputs kept), "LEAVE id".
class KeepingTarget : public OutputTarget {
 public:
  struct Sent {
    std::string what;
    std::vector<UserOutput> users;
  };
  explicit KeepingTarget(std::vector<Sent>* sent) : sent_(sent) {}
  std::string name() const override { return "keeper"; }
  depthcap::Status SendFrame(const std::vector<UserOutput>& users) override {
    sent_->push_back({"FRAME", users});
    return depthcap::Status::Ok();
  }
  depthcap::Status SendEvent(int id, PresenceChange c) override {
    sent_->push_back({(c == PresenceChange::kEntered ? "ENTER " : "LEAVE ") + std::to_string(id), {}});
    return depthcap::Status::Ok();
  }
  depthcap::Status SendLeaveAll() override { return depthcap::Status::Ok(); }
  depthcap::Status SendStatus(const StatusReport& r) override {
    sent_->push_back(
        {"STATUS users " + std::to_string(r.users) + " dropped " + std::to_string(r.dropped_detections), {}});
    return depthcap::Status::Ok();
  }

 private:
  std::vector<Sent>* sent_;
};

// A receiver whose host refuses every datagram (as a closed port does).
class RefusingTarget : public OutputTarget {
 public:
  std::string name() const override { return "refusing"; }
  depthcap::Status SendFrame(const std::vector<UserOutput>&) override { return Refused(); }
  depthcap::Status SendEvent(int, PresenceChange) override { return Refused(); }
  depthcap::Status SendLeaveAll() override { return depthcap::Status::Ok(); }
  depthcap::Status SendStatus(const StatusReport&) override { return Refused(); }

 private:
  static depthcap::Status Refused() {
    return depthcap::Status::IOError("osc target 127.0.0.1:9 send: Connection refused");
  }
};

std::string TempDir() {
  std::string t = (std::filesystem::temp_directory_path() / "depthcapd-test-XXXXXX").string();
  REQUIRE(::mkdtemp(t.data()) != nullptr);
  return t;
}

DepthFrame PersonFrame() {
  SyntheticRecording r;
  r.motion = "idle";
  r.placement.z_mm = 3000;
  r.frames = 1;
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  DepthFrame f;
  std::optional<Skeleton> truth;
  REQUIRE(*(*source)->Next(&f, &truth));
  return f;
}

// A model whose identity says which load it came from; fails while *fail is set.
ModelLoadFn CountingLoader(std::shared_ptr<std::atomic<int>> loads, std::shared_ptr<std::atomic<bool>> fail) {
  return [loads, fail]() -> ModelResult {
    const int n = ++*loads;
    if (*fail) return depthcap::Status::Corruption("test.db: not an SQLite file");
    MotionDatabase db;
    db.identity = "identity-" + std::to_string(n);
    return MatchingModel::Build(std::move(db), ModelOptions{});
  };
}

std::string ReadIdentity(const std::string& dir) {
  std::ifstream in(dir + "/database.identity");
  std::string line;
  std::getline(in, line);
  return line;
}

struct Fixture {
  Events events;
  std::shared_ptr<testing::FakeCamera> camera = std::make_shared<testing::FakeCamera>();
  std::shared_ptr<std::atomic<int>> loads = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<bool>> fail = std::make_shared<std::atomic<bool>>(false);
  ServiceSettings settings;
  PipelineOptions pipeline;
  std::unique_ptr<RecordingManager> manager;
  std::vector<int> entered;  // the ids of the users entering, in order (read after Run)

  explicit Fixture(std::chrono::microseconds watchdog = 0us) {
    camera->frame = PersonFrame();
    settings.config.runtime_dir = TempDir();
    settings.config.reconnect_min_s = 0.01;
    settings.config.reconnect_max_s = 0.01;
    manager = std::make_unique<RecordingManager>(&events, watchdog);
  }
  std::unique_ptr<Service> Make() {
    ServiceDeps deps;
    deps.open_camera = testing::FakeOpener(camera);
    deps.load_model = CountingLoader(loads, fail);
    deps.targets.push_back(std::make_unique<RecordingTarget>(&events, "", &entered));
    deps.manager = manager.get();
    deps.log = [this](LogPriority, const std::string& text) { events.Add("LOG " + text); };
    return std::make_unique<Service>(settings, pipeline, std::move(deps));
  }
};

std::string Joined(const std::vector<std::string>& list) {
  std::string out;
  for (const std::string& s : list) out += s + "\n";
  return out;
}

size_t IndexOf(const std::vector<std::string>& list, const std::string& prefix, size_t from = 0) {
  for (size_t i = from; i < list.size(); ++i) {
    if (list[i].rfind(prefix, 0) == 0) return i;
  }
  return list.size();
}

}  // namespace

TEST_CASE("READY before the camera opened, every frame sent in order, a stop after --frames", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 20;
  fx.settings.max_frames = 20;
  fx.settings.deterministic = true;
  auto service = fx.Make();
  CHECK(service->Run() == 0);
  const std::vector<std::string> e = fx.events.Copy();
  const size_t ready = IndexOf(e, "READY"), opened = IndexOf(e, "LOG camera open");
  REQUIRE(opened < e.size());
  CHECK(ready < opened);
  CHECK(fx.events.Count("READY") == 1);
  CHECK(IndexOf(e, "STATUS=waiting for camera (") < ready);
  std::vector<uint64_t> frames;
  for (const std::string& s : e) {
    if (s.rfind("FRAME ", 0) == 0) frames.push_back(std::stoull(s.substr(6)));
  }
  // The user enters with the second frame (hysteresis 2); from then on every frame.
  REQUIRE(frames.size() == 19);
  for (size_t i = 0; i < frames.size(); ++i) CHECK(frames[i] == i + 2);
  CHECK(IndexOf(e, "ENTER") < IndexOf(e, "FRAME "));
  CHECK(service->figures().dropped == 0);
  CHECK(service->figures().capture_to_send.count() == 20);
  CHECK(IndexOf(e, "STOPPING") < e.size());
  // The stop tells the receivers the user left, after the last frame.
  size_t last_frame = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    if (e[i].rfind("FRAME ", 0) == 0) last_frame = i;
  }
  CHECK(fx.events.Count("LEAVEALL") == 1);
  CHECK(IndexOf(e, "LEAVEALL") > last_frame);
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-1");
  // Deterministic: status by frame count (every 30 frames at 30 fps): frame 0 only.
  CHECK(fx.events.Count("OSCSTATUS streaming identity-1") == 1);
}

TEST_CASE("the end of a recording without repeat stops the service: exit 0", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 20;
  fx.camera->recording = true;
  fx.settings.deterministic = true;
  auto service = fx.Make();
  int rc = -1;
  std::thread run([&] { rc = service->Run(); });
  for (int guard = 0; fx.events.Count("STOPPING") == 0 && guard < 2000; ++guard) std::this_thread::sleep_for(5ms);
  service->RequestStop();  // a test that would otherwise hang: never needed when it passes
  run.join();
  const std::vector<std::string> e = fx.events.Copy();
  INFO(Joined(e));
  CHECK(rc == 0);
  CHECK(service->figures().frames == 20);  // every frame, then the stop
  const size_t ended = IndexOf(e, "LOG camera: fake camera: the recording ended (camera.repeat = false): stopping");
  REQUIRE(ended < e.size());
  CHECK(IndexOf(e, "STOPPING") > ended);
  CHECK(fx.events.Count("LOG camera lost") == 0);
  CHECK(fx.camera->opens == 1);
  CHECK(IndexOf(e, "LEAVEALL") > ended);
}

TEST_CASE("a learned room is announced once the camera opens; a still view is all room", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 20;
  fx.settings.max_frames = 20;
  fx.settings.deterministic = true;
  fx.pipeline.background.learn_frames = 5;
  auto service = fx.Make();
  CHECK(service->Run() == 0);
  const std::vector<std::string> e = fx.events.Copy();
  INFO(Joined(e));
  const size_t opened = IndexOf(e, "LOG camera open"),
               learning = IndexOf(e, "LOG learning the empty room from the first 5 frames: nobody is seen until then");
  REQUIRE(learning < e.size());
  CHECK(opened < learning);
  CHECK(fx.events.Count("LOG learning the empty room") == 1);
  // The fake camera shows one still frame of a person: learned as the room, and never
  // seen after it (someone in view while the room is learned is hidden until they move).
  CHECK(fx.events.Count("ENTER") == 0);
  CHECK(fx.events.Count("FRAME ") == 0);
}

TEST_CASE("no camera at start: READY, STATUS= says waiting, the watchdog fed, frames once it is plugged in",
          "[daemon][service]") {
  Fixture fx(200ms);
  fx.camera->plugged = false;
  fx.camera->frames_per_open = 100000000;
  fx.settings.config.camera_uri = "fake://0";
  fx.settings.config.reconnect_min_s = 0.02;
  fx.settings.config.reconnect_max_s = 0.05;
  auto service = fx.Make();
  std::thread run([&] { service->Run(); });
  // Waiting, across several failed opens and two 1 Hz status lines.
  for (int guard = 0; (fx.camera->opens < 5 || fx.events.Count("STATUS=") < 3) && guard < 4000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  const std::vector<std::string> waiting = fx.events.Copy();
  fx.camera->plugged = true;
  for (int guard = 0; fx.events.Count("FRAME") < 5 && guard < 4000; ++guard) std::this_thread::sleep_for(5ms);
  service->RequestStop();
  run.join();
  INFO(Joined(waiting));
  CHECK(fx.camera->opens >= 5);
  CHECK(IndexOf(waiting, "READY") < waiting.size());
  CHECK(IndexOf(waiting, "LOG camera open") == waiting.size());
  CHECK(IndexOf(waiting, "STATUS=waiting for camera (fake://0): not found: fake: no device; database identity-1") <
        waiting.size());
  // Logged once, not at every retry.
  size_t told = 0;
  for (const std::string& e : waiting)
    told += e.rfind("LOG waiting for camera (fake://0): not found: fake: no device", 0) == 0;
  CHECK(told == 1);
  // The watchdog is fed while the camera is awaited: pings between the later status lines.
  const size_t first = IndexOf(waiting, "STATUS=waiting"), second = IndexOf(waiting, "STATUS=waiting", first + 1),
               third = IndexOf(waiting, "STATUS=waiting", second + 1);
  REQUIRE(third < waiting.size());
  CHECK(IndexOf(waiting, "WATCHDOG", second) < third);
  CHECK(fx.events.Count("READY") == 1);
  CHECK(fx.events.Count("LOG camera open: fake camera") == 1);
  CHECK(fx.events.Count("FRAME") >= 5);
  CHECK(fx.events.Count("STATUS=camera streaming: fake camera") >= 1);
}

TEST_CASE("a database that fails at start: exit 1, never READY", "[daemon][service]") {
  Fixture fx;
  *fx.fail = true;
  auto service = fx.Make();
  CHECK(service->Run() == 1);
  CHECK(fx.events.Count("READY") == 0);
  CHECK(fx.events.Count("STATUS=failed: cannot load the motion database") == 1);
}

// Fails with NotFound, as LoadMotionDatabase does, until a file exists at `path`.
ModelLoadFn LoaderOfFile(const std::string& path) {
  return [path]() -> ModelResult {
    if (!std::filesystem::exists(path)) return depthcap::Status::NotFound(path + ": no such database file");
    MotionDatabase db;
    db.identity = "identity-synced";
    return MatchingModel::Build(std::move(db), ModelOptions{});
  };
}

TEST_CASE("no database file at start: live skeleton streamed, said so, loaded on reload", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 100000000;
  fx.settings.config.database_path = fx.settings.config.runtime_dir + "/motions.db";
  ServiceDeps deps;
  deps.open_camera = testing::FakeOpener(fx.camera);
  deps.load_model = LoaderOfFile(fx.settings.config.database_path);
  deps.targets.push_back(std::make_unique<RecordingTarget>(&fx.events));
  deps.manager = fx.manager.get();
  deps.log = [&fx](LogPriority, const std::string& text) { fx.events.Add("LOG " + text); };
  Service service(fx.settings, PipelineOptions{}, std::move(deps));
  int rc = -1;
  std::thread run([&] { rc = service.Run(); });
  for (int guard = 0; fx.events.Count("FRAME") < 5 && guard < 2000; ++guard) std::this_thread::sleep_for(5ms);
  CHECK(fx.events.Count("FRAME") >= 5);  // the live skeleton goes out
  CHECK(fx.events.Count("READY") == 1);
  CHECK(fx.events.Count("LOG no motion database at " + fx.settings.config.database_path) == 1);
  CHECK(!std::filesystem::exists(fx.settings.config.runtime_dir + "/database.identity"));
  for (int guard = 0; fx.events.Count("STATUS=camera streaming") == 0 && guard < 2000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  bool said = false;
  for (const std::string& e : fx.events.Copy()) {
    said |=
        e.rfind("STATUS=camera streaming", 0) == 0 && e.find("database -; no motion database at") != std::string::npos;
  }
  CHECK(said);
  { std::ofstream(fx.settings.config.database_path) << "synced"; }
  service.RequestReload();
  for (int guard = 0; ReadIdentity(fx.settings.config.runtime_dir) != "identity-synced" && guard < 2000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-synced");
  service.RequestStop();
  run.join();
  CHECK(rc == 0);
  CHECK(service.figures().reloads == 1);
}

TEST_CASE("SIGHUP reload: a new database is swapped in, a failing one keeps the old", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 100000000;
  auto service = fx.Make();
  int rc = -1;
  std::thread run([&] { rc = service->Run(); });
  for (int guard = 0; fx.events.Count("FRAME") < 5 && guard < 2000; ++guard) std::this_thread::sleep_for(5ms);
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-1");
  service->RequestReload();
  for (int guard = 0; ReadIdentity(fx.settings.config.runtime_dir) != "identity-2" && guard < 2000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-2");
  *fx.fail = true;
  service->RequestReload();
  for (int guard = 0; fx.events.Count("STATUS=") == 0 || fx.events.Count("LOG database reload failed") == 0; ++guard) {
    if (guard > 2000) break;
    std::this_thread::sleep_for(5ms);
  }
  CHECK(fx.events.Count("LOG database reload failed, keeping identity identity-2") == 1);
  const size_t frames_then = fx.events.Count("FRAME");
  for (int guard = 0; fx.events.Count("FRAME") < frames_then + 5 && guard < 2000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  CHECK(fx.events.Count("FRAME") >= frames_then + 5);  // the stream goes on
  service->RequestStop();
  run.join();
  CHECK(rc == 0);
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-2");
  CHECK(fx.events.Count("RELOADING") == 2);
  CHECK(fx.events.Count("READY") == 3);  // start, and after each reload
  CHECK(service->figures().reloads == 1);
  CHECK(service->figures().reload_failures == 1);
}

// Runs the service until two more 1 Hz STATUS= lines follow the camera's loss (the
// frames have stopped for over a second), then stops it; the events in order.
std::vector<std::string> RunPastTheLoss(Fixture& fx) {
  auto service = fx.Make();
  std::thread run([&] { service->Run(); });
  for (int guard = 0; fx.events.Count("STATUS=camera reconnecting") == 0 && guard < 4000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  const size_t lines = fx.events.Count("STATUS=");
  for (int guard = 0; fx.events.Count("STATUS=") < lines + 2 && guard < 1000; ++guard) std::this_thread::sleep_for(5ms);
  service->RequestStop();
  run.join();
  return fx.events.Copy();
}

TEST_CASE("WATCHDOG=1 while frames flow and while a lost camera is retried; the loss shows in STATUS=",
          "[daemon][service]") {
  Fixture fx(200ms);
  fx.camera->frames_per_open = 60;  // 60 frames, each as soon as the pipeline is free
  fx.camera->opens_allowed = 1;     // then gone: every reopen fails at once
  fx.settings.deterministic = true;
  fx.settings.config.reconnect_min_s = 0.05;
  fx.settings.config.reconnect_max_s = 0.2;
  const std::vector<std::string> e = RunPastTheLoss(fx);
  const size_t lost = IndexOf(e, "STATUS=camera reconnecting");
  REQUIRE(lost < e.size());
  CHECK(fx.events.Count("LOG camera lost: not found: fake: end of stream") == 1);
  CHECK(IndexOf(e, "WATCHDOG") < lost);  // while the frames flowed
  const size_t next = IndexOf(e, "STATUS=", lost + 1), later = IndexOf(e, "STATUS=", next + 1);
  REQUIRE(later < e.size());
  CHECK(IndexOf(e, "WATCHDOG", next) < later);  // and on, a second into the retries
  CHECK(fx.camera->opens > 3);
}

TEST_CASE("no WATCHDOG=1 once frames stopped and no reopen is even attempted (a stuck driver)", "[daemon][service]") {
  Fixture fx(200ms);
  fx.camera->frames_per_open = 60;
  fx.camera->opens_allowed = 1;
  fx.camera->stuck_open_ms = 7500;  // the first reopen hangs past the retry window
  fx.settings.deterministic = true;
  fx.settings.config.reconnect_min_s = 0.05;
  fx.settings.config.reconnect_max_s = 0.05;
  fx.settings.config.camera_timeout_ms = 100;  // retry window: 0.05 + 0.1 + 5 s
  auto service = fx.Make();
  std::thread run([&] { service->Run(); });
  for (int guard = 0; fx.events.Count("STATUS=camera reconnecting") == 0 && guard < 4000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  std::this_thread::sleep_for(6500ms);  // past the window, the open still hanging
  const std::vector<std::string> e = fx.events.Copy();
  service->RequestStop();
  run.join();  // bounded: the hanging open returns after 7.5 s
  const size_t lost = IndexOf(e, "STATUS=camera reconnecting");
  REQUIRE(lost < e.size());
  size_t last_ping = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    if (e[i] == "WATCHDOG") last_ping = i;
  }
  // The status lines of the last second carry no ping between them.
  size_t status_lines_after = 0;
  for (size_t i = last_ping; i < e.size(); ++i) status_lines_after += e[i].rfind("STATUS=", 0) == 0;
  CHECK(status_lines_after >= 1);
  CHECK(fx.camera->opens == 2);
}

TEST_CASE("receivers hear of a lost camera at once, and frames resume after the reconnection", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 3;
  auto service = fx.Make();
  std::thread run([&] { service->Run(); });
  for (int guard = 0; fx.events.Count("LOG camera back") == 0 && guard < 4000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  service->RequestStop();
  run.join();
  const std::vector<std::string> e = fx.events.Copy();
  const size_t lost = IndexOf(e, "OSCSTATUS reconnecting");
  REQUIRE(lost < e.size());
  CHECK(IndexOf(e, "OSCSTATUS streaming", lost) < e.size());
  CHECK(fx.events.Count("LOG camera back") >= 1);
}

TEST_CASE("a lost camera: the frames before it, the leave, then a new enter once it is back", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 6;
  fx.settings.max_frames = 12;  // two opens
  fx.settings.deterministic = true;
  auto service = fx.Make();
  CHECK(service->Run() == 0);
  std::vector<std::string> users;
  for (const std::string& s : fx.events.Copy()) {
    if (s == "ENTER" || s == "LEAVEALL" || s.rfind("FRAME ", 0) == 0) users.push_back(s);
  }
  // The user enters with the second frame of each open (the pipeline starts afresh
  // after the loss), and leaves at the loss and at the stop.
  const std::vector<std::string> want = {"ENTER", "FRAME 2", "FRAME 3", "FRAME 4", "FRAME 5", "FRAME 6", "LEAVEALL",
                                         "ENTER", "FRAME 2", "FRAME 3", "FRAME 4", "FRAME 5", "FRAME 6", "LEAVEALL"};
  INFO(Joined(fx.events.Copy()));
  CHECK(users == want);
  CHECK(fx.entered == std::vector<int>{1, 2});  // after the outage a new id, never 1 again
}

TEST_CASE("a target whose sends fail: the first failure logged with its reason, the rest counted",
          "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 30;
  fx.settings.max_frames = 30;
  fx.settings.deterministic = true;
  fx.settings.config.heartbeat_hz = 10;  // a status every 3 frames
  ServiceDeps deps;
  deps.open_camera = testing::FakeOpener(fx.camera);
  deps.load_model = CountingLoader(fx.loads, fx.fail);
  deps.targets.push_back(std::make_unique<RefusingTarget>());
  deps.targets.push_back(std::make_unique<RecordingTarget>(&fx.events));
  deps.manager = fx.manager.get();
  deps.log = [&fx](LogPriority, const std::string& text) { fx.events.Add("LOG " + text); };
  Service service(fx.settings, PipelineOptions{}, std::move(deps));
  CHECK(service.Run() == 0);
  // 29 frames (from the second on: the refused enter event, the frame not tried) and 10 heartbeats.
  CHECK(service.figures().send_errors == 29 + 10);
  CHECK(fx.events.Count("LOG target refusing: send failed: ") == 1);
  CHECK(fx.events.Count(
            "LOG target refusing: send failed: I/O error: osc target 127.0.0.1:9 send: Connection refused") == 1);
  // The rest were summed up at the stop, in one line.
  CHECK(fx.events.Count("LOG target refusing: 38 more send errors in the last ") == 1);
  // The heartbeat counts them: the last one (frame 28) after 9 heartbeats and 27 frames failed.
  CHECK(fx.events.Count("OSCSTATUS streaming identity-1 errors 0") == 1);
  CHECK(fx.events.Count("OSCSTATUS streaming identity-1 errors 36") == 1);
}

TEST_CASE("a reload with a re-read config swaps the targets when they changed", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 100000000;
  auto service_deps_reload = [&fx](int port) {
    return [&fx, port]() -> ReloadResult {
      Reloaded r;
      MotionDatabase db;
      db.identity = "identity-config";
      r.model = MatchingModel::Build(std::move(db), ModelOptions{});
      r.has_settings = true;
      r.settings = fx.settings;
      TargetConfig t;
      t.port = static_cast<uint16_t>(port);
      r.settings.config.targets = {t};
      r.settings.config.window = 3;             // needs a restart: named in the log
      r.settings.config.log_level = "warning";  // applied through deps.set_log_level
      r.targets.push_back(std::make_unique<RecordingTarget>(&fx.events, "NEW "));
      return r;
    };
  };
  ServiceDeps deps;
  deps.open_camera = testing::FakeOpener(fx.camera);
  deps.load_model = CountingLoader(fx.loads, fx.fail);
  deps.reload = service_deps_reload(9100);
  deps.targets.push_back(std::make_unique<RecordingTarget>(&fx.events));
  deps.manager = fx.manager.get();
  deps.log = [&fx](LogPriority, const std::string& text) { fx.events.Add("LOG " + text); };
  deps.set_log_level = [&fx](const std::string& level) { fx.events.Add("LEVEL " + level); };
  Service service(fx.settings, PipelineOptions{}, std::move(deps));
  std::thread run([&] { service.Run(); });
  for (int guard = 0; fx.events.Count("FRAME") < 3 && guard < 2000; ++guard) std::this_thread::sleep_for(5ms);
  service.RequestReload();
  for (int guard = 0; fx.events.Count("NEW FRAME") < 3 && guard < 2000; ++guard) std::this_thread::sleep_for(5ms);
  service.RequestStop();
  run.join();
  CHECK(fx.events.Count("NEW FRAME") >= 3);
  const std::vector<std::string> e = fx.events.Copy();
  const size_t first_new = IndexOf(e, "NEW FRAME");
  CHECK(IndexOf(e, "FRAME", first_new) == e.size());  // the old target got nothing after
  CHECK(fx.events.Count("LOG config: changes to matching apply at the next start") == 1);
  CHECK(fx.events.Count("LEVEL warning") == 1);
  CHECK(fx.events.Count("LOG config: log.level is now warning (was info)") == 1);
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-config");
}

TEST_CASE("a refused configuration on reload is logged as one, the running one kept", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 100000000;
  ServiceDeps deps;
  deps.open_camera = testing::FakeOpener(fx.camera);
  deps.load_model = CountingLoader(fx.loads, fx.fail);
  deps.reload = []() -> ReloadResult {
    return ConfigRefused(Status::InvalidArgument("live.toml:3: matching.window must be between 1 and 64, not 0"));
  };
  deps.targets.push_back(std::make_unique<RecordingTarget>(&fx.events));
  deps.manager = fx.manager.get();
  deps.log = [&fx](LogPriority, const std::string& text) { fx.events.Add("LOG " + text); };
  Service service(fx.settings, PipelineOptions{}, std::move(deps));
  std::thread run([&] { service.Run(); });
  for (int guard = 0; fx.events.Count("FRAME") < 3 && guard < 2000; ++guard) std::this_thread::sleep_for(5ms);
  service.RequestReload();
  for (int guard = 0; fx.events.Count("LOG configuration refused") == 0 && guard < 2000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  const size_t frames_then = fx.events.Count("FRAME");
  for (int guard = 0; fx.events.Count("FRAME") < frames_then + 3 && guard < 2000; ++guard) {
    std::this_thread::sleep_for(5ms);
  }
  service.RequestStop();
  run.join();
  INFO(Joined(fx.events.Copy()));
  CHECK(fx.events.Count("LOG configuration refused, the running one is kept (database reload failed, keeping "
                        "identity identity-1): live.toml:3: matching.window must be between 1 and 64, not 0") == 1);
  CHECK(fx.events.Count("STATUS=") > 0);
  CHECK(fx.events.Count("FRAME") >= frames_then + 3);  // the stream goes on
  CHECK(ReadIdentity(fx.settings.config.runtime_dir) == "identity-1");
  CHECK(IsConfigRefused(ConfigRefused(Status::IOError("x"))));
  CHECK(ConfigRefusedReason(ConfigRefused(Status::IOError("live.toml: cannot read"))).find("configuration") ==
        std::string::npos);
  CHECK_FALSE(IsConfigRefused(Status::Corruption("db.db: bad hash")));
}

TEST_CASE("one person: the service sends what LivePipeline gives, as user 1", "[daemon][service]") {
  Fixture fx;
  fx.camera->frames_per_open = 12;
  fx.settings.max_frames = 12;
  fx.settings.deterministic = true;
  fx.settings.config.heartbeat_hz = 10;  // a status every 3 frames
  std::vector<KeepingTarget::Sent> sent;
  ServiceDeps deps;
  deps.open_camera = testing::FakeOpener(fx.camera);
  deps.load_model = CountingLoader(fx.loads, fx.fail);
  deps.targets.push_back(std::make_unique<KeepingTarget>(&sent));
  deps.manager = fx.manager.get();
  deps.log = [](LogPriority, const std::string&) {};
  Service service(fx.settings, PipelineOptions{}, std::move(deps));
  REQUIRE(service.Run() == 0);
  // The same frames through LivePipeline, as the service sent them before it followed
  // several users: the enter event, every present frame, nothing else.
  MotionDatabase db;
  db.identity = "identity-1";
  LivePipeline live(PipelineOptions{}, MatchingModel::Build(std::move(db), ModelOptions{}));
  std::vector<std::string> want;
  std::vector<PipelineOutput> want_frames;
  for (uint64_t n = 1; n <= 12; ++n) {
    DepthFrame f = fx.camera->frame;
    f.frame_number = n;
    f.capture_time_us = static_cast<int64_t>(n) * 33333;
    const PipelineOutput out = live.Process(f);
    if (out.change == PresenceChange::kEntered) want.push_back("ENTER 1");
    if (out.user_present && out.has_skeleton) {
      want.push_back("FRAME");
      want_frames.push_back(out);
    }
    if ((n - 1) % 3 == 0) want.push_back(std::string("STATUS users ") + (out.user_present ? "1" : "0") + " dropped 0");
  }
  std::vector<std::string> got;
  std::vector<PipelineOutput> got_frames;
  for (const KeepingTarget::Sent& s : sent) {
    got.push_back(s.what);
    if (s.what != "FRAME") continue;
    REQUIRE(s.users.size() == 1);
    CHECK(s.users[0].user_id == 1);
    got_frames.push_back(s.users[0].frame);
  }
  CHECK(Joined(got) == Joined(want));
  REQUIRE(got_frames.size() == want_frames.size());
  REQUIRE(want_frames.size() == 11);
  for (size_t i = 0; i < got_frames.size(); ++i) {
    const PipelineOutput &a = got_frames[i], &b = want_frames[i];
    CHECK(a.frame_number == b.frame_number);
    CHECK(a.change == b.change);
    CHECK(a.held == b.held);
    CHECK(a.matched == b.matched);
    CHECK(std::memcmp(&a.skeleton, &b.skeleton, sizeof a.skeleton) == 0);
  }
}
