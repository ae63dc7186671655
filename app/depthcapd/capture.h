// CaptureThread: the thread that owns the camera. It opens the frame source, reads
// frames as fast as the source delivers them and hands each to the FrameMailbox
// (newest replaces unconsumed: the camera never waits for the pipeline), or, in
// deterministic replay, waits for the pipeline so no frame is lost.
//
// Camera loss: a source that fails (NotFound, IOError: no frame within the time-out,
// a vanished device), ends while live (a finite virtual camera) or that the USB
// hot-plug watcher reports removed is closed; the state becomes "reconnecting" and
// the source is reopened after a back-off of reconnect_min_s doubling to
// reconnect_max_s (interrupted by Stop() and cut short by DeviceArrived()). Never a
// busy loop: every reopen waits at least reconnect_min_s.
//
// End of a recording: a source whose ended() is true when Next() fails (an .oni
// played without repeat, past its last frame) is closed and not reopened: the state
// becomes "ended" (detail: "<source>: the recording ended") and the thread finishes.
//
// Thread-safety: Start/Stop from one controlling thread; status(), DeviceRemoved(),
// DeviceArrived() from any thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/depthcapd/mailbox.h"
#include "lib/core/depth_frame.h"
#include "lib/core/status.h"

namespace depthcap::daemon {

// A source of depth frames (the OpenNI2 frame source in the daemon; fakes in tests).
class CaptureSource {
 public:
  virtual ~CaptureSource() = default;
  // The next frame; any error means the camera is lost (see above).
  virtual Result<DepthFrame> Next() = 0;
  virtual std::string description() const = 0;  // for logs: URI and device name
  virtual double fps() const = 0;               // nominal, 0 = unknown
  // True once a recording that does not repeat has delivered its last frame (Next()
  // then fails): the capture stops instead of reconnecting. Live sources: false.
  virtual bool ended() const { return false; }
};

// Opens a source; called on the capture thread for every (re)connection.
using SourceOpener = std::function<Result<std::unique_ptr<CaptureSource>>()>;

enum class CameraState { kStarting, kStreaming, kReconnecting, kEnded, kStopped };
// "starting", "streaming", "reconnecting", "ended", "stopped".
const char* CameraStateName(CameraState state);

struct CaptureOptions {
  double reconnect_min_s = 1.0;
  double reconnect_max_s = 30.0;
  bool deterministic = false;  // wait for the consumer instead of dropping
};

struct CaptureStatus {
  CameraState state = CameraState::kStarting;
  std::string detail;       // the source while streaming; the last error otherwise
  double fps = 0;           // the source's nominal rate
  uint64_t opened = 0;      // successful opens (1 + reconnections)
  uint64_t lost = 0;        // camera losses
  uint64_t frames = 0;      // frames received from sources (CapturedFrame::sequence of the last)
  uint64_t attempts = 0;    // opens tried (the first and every reconnection attempt)
  uint64_t generation = 0;  // +1 on every state change
};

class CaptureThread {
 public:
  CaptureThread(SourceOpener opener, const CaptureOptions& options, FrameMailbox* mailbox);
  ~CaptureThread();  // Stop()

  void Start();
  // Stops and joins; bounded by one Next() time-out of the source.
  void Stop();
  void DeviceRemoved();
  void DeviceArrived();
  CaptureStatus status() const;
  // The state changes since the last call, oldest first (at most kMaxChanges: the
  // oldest go first), so a quick lost-and-back is never missed.
  std::vector<CaptureStatus> TakeChanges();
  static constexpr size_t kMaxChanges = 16;

 private:
  void Run();
  bool Stream(CaptureSource& source);  // true when the recording ended
  void SetState(CameraState state, const std::string& detail);
  bool WaitBackoff(double seconds);  // false when stopping

  SourceOpener opener_;
  CaptureOptions options_;
  FrameMailbox* mailbox_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool arrived_ = false;
  std::atomic<bool> removed_{false};
  CaptureStatus status_;
  std::deque<CaptureStatus> changes_;
};

}  // namespace depthcap::daemon
