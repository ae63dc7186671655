// Service: the daemon's main loop, on the calling thread.
//
//   start:  load the database and build its model (failure: exit 1), write its
//           identity, READY=1, start the capture thread. READY=1 does not wait for
//           the camera: until it opens, STATUS= says "waiting for camera (URI):
//           <why not>" and the capture thread retries with its back-off (logged
//           once at warning level, later reasons at info); then STATUS= shows the
//           frame rate. No file at database.path (a fresh install) is not a
//           failure: the live skeleton is streamed without matching, the log and
//           STATUS= say so, no identity file is written, and a reload loads the
//           database once it is there.
//   frames: mailbox -> MultiPipeline (at most matching.max_users users) -> every
//           target (the enter events, by id; one frame of every present user, by
//           id; the leave events, by id: with one person what LivePipeline gave);
//           dropped frames and dropped detections (people beyond max_users) are
//           counted; capture-to-send latency kept.
//           A failed send is counted (figures, and the heartbeat's send_errors) and
//           logged: the first of a target at once, the rest summed up once a
//           minute (send_errors.h).
//   leave:  every target gets the leave event of each user it announced when the
//           service stops (SIGTERM, max_frames), when the camera is lost (the
//           frames delivered before the loss go first; the pipeline then starts
//           afresh, so a user still there enters again once the camera is back)
//           and when a reload replaces the targets.
//   status: a status message to every target at heartbeat_hz (deterministic
//           replay: every fps/heartbeat_hz frames, with times from the frames, so
//           the stream is the same in every run); STATUS= lines at 1 Hz and on
//           every camera state change; the camera lost/back is also logged.
//   watchdog: WATCHDOG=1, at a quarter of the period, while frames flow (a frame
//           within the last half watchdog period) or while a lost camera is being
//           retried or awaited at start (state starting/reconnecting and an open
//           attempted within reconnect_max_s + camera_timeout + 5 s; READY=1
//           counts as the first attempt): an unplugged or absent camera is a
//           reported outage, not a failure. A capture stuck inside a driver (no
//           frames, no attempts) or a stuck main loop stops the pings: systemd
//           restarts the service.
//   reload: RequestReload() (SIGHUP) runs deps.reload in the background (the
//           daemon's reads the config again, then the database it names); on
//           success the model (and, with a re-read config, the targets and the
//           heartbeat rate) are swapped between two frames and the identity file
//           rewritten, and log.level applied (deps.set_log_level); settings that
//           need a restart are named in the log; on
//           failure everything stays as it was, and the error is logged and shown
//           in STATUS=: "configuration refused, the running one is kept (database
//           reload failed, keeping identity X): <file:line: why>" for a refused
//           configuration (IsConfigRefused), "database reload failed, keeping
//           identity X: <why>" for a database that did not load.
//   end:    a recording that does not repeat (camera.repeat = false) and has played
//           its last frame (capture state "ended"): its last frames are sent, the
//           log says "camera: <source>: the recording ended (camera.repeat =
//           false): stopping", then the service stops as below.
//   stop:   RequestStop() (SIGTERM/SIGINT), max_frames or the end of a recording:
//           STOPPING=1, capture stopped and joined (bounded by the camera time-out),
//           exit 0.
//
// Thread-safety: Run() on one thread; RequestStop/RequestReload/DeviceRemoved/
// DeviceArrived from any thread (signal and hot-plug threads).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/depthcapd/capture.h"
#include "app/depthcapd/latency.h"
#include "app/depthcapd/mailbox.h"
#include "app/depthcapd/manager.h"
#include "app/depthcapd/model_loader.h"
#include "app/depthcapd/output.h"
#include "app/depthcapd/send_errors.h"
#include "app/depthcapd/settings.h"
#include "lib/pipeline/multi_pipeline.h"

namespace depthcap::daemon {

struct ServiceDeps {
  SourceOpener open_camera;
  ModelLoadFn load_model;  // at start
  ReloadFn reload;         // on SIGHUP; empty: load_model again
  std::vector<std::unique_ptr<OutputTarget>> targets;
  ServiceManager* manager = nullptr;  // not owned; REQUIRES non-null
  LogFn log;                          // REQUIRES non-null
  // Sets deps.log's least level (a log.level name) when a reload changes log.level;
  // empty: such a change is logged as applying at the next start.
  std::function<void(const std::string& level)> set_log_level;
};

struct ServiceFigures {
  uint64_t frames = 0;              // processed
  uint64_t dropped = 0;             // replaced in the mailbox
  uint64_t sent_frames = 0;         // frames with a user sent to the targets
  uint64_t dropped_detections = 0;  // people left out (MultiOutput::dropped, summed)
  uint64_t send_errors = 0;
  uint64_t reloads = 0, reload_failures = 0;
  LatencyStats capture_to_send, mailbox_wait, pipeline;
};

class Service {
 public:
  Service(const ServiceSettings& settings, const PipelineOptions& pipeline, ServiceDeps deps);
  ~Service();

  // Returns the process exit code: 0 after a stop, 1 when start-up failed.
  int Run();

  void RequestStop();
  void RequestReload();
  void DeviceRemoved();
  void DeviceArrived();

  const ServiceFigures& figures() const { return figures_; }  // after Run()

 private:
  struct Loop;
  bool Start(Loop* loop);
  void Ready(Loop* loop);
  void Step(Loop* loop);
  void HandleFrame(Loop* loop, CapturedFrame item);
  bool Done() const;  // stop asked, the recording ended or max_frames reached
  void HandleCamera(Loop* loop, std::optional<CapturedFrame>* item);
  void CameraChanged(Loop* loop, const CaptureStatus& status);
  void FramesBefore(Loop* loop, uint64_t sequence, std::optional<CapturedFrame>* item);
  void CameraLost(Loop* loop);
  void LeaveAll();
  void CountSend(const OutputTarget& target, const Status& s);
  void HandleReload(Loop* loop);
  void ApplySettings(Reloaded* reloaded);
  void ApplyLogLevel(const std::string& level);
  void Heartbeat(Loop* loop, bool by_frame);
  void FeedWatchdog(Loop* loop);
  bool Retrying(Loop* loop, std::chrono::steady_clock::time_point now) const;  // a lost camera being retried
  void SendToTargets(const MultiOutput& out);
  std::unique_ptr<MultiPipeline> NewPipeline(std::shared_ptr<const MatchingModel> model) const;
  void SendStatus(Loop* loop, double uptime_s);
  std::string StatusLine(const Loop& loop) const;
  std::string CameraName() const;  // "(URI)", or what an empty URI opens

  ServiceSettings settings_;
  PipelineOptions pipeline_options_;
  ServiceDeps deps_;
  FrameMailbox mailbox_;
  std::unique_ptr<CaptureThread> capture_;
  ModelLoader loader_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> reload_{false};
  bool ended_ = false;  // the recording ended (pipeline thread only)
  ServiceFigures figures_;
  SendErrorLog send_log_;
};

}  // namespace depthcap::daemon
