#include "app/depthcapd/capture.h"

#include <chrono>
#include <utility>

#include "app/depthcapd/backoff.h"

namespace depthcap::daemon {

const char* CameraStateName(CameraState state) {
  switch (state) {
    case CameraState::kStarting: return "starting";
    case CameraState::kStreaming: return "streaming";
    case CameraState::kReconnecting: return "reconnecting";
    case CameraState::kEnded: return "ended";
    case CameraState::kStopped: return "stopped";
  }
  return "?";
}

CaptureThread::CaptureThread(SourceOpener opener, const CaptureOptions& options, FrameMailbox* mailbox)
    : opener_(std::move(opener)), options_(options), mailbox_(mailbox) {}

CaptureThread::~CaptureThread() { Stop(); }

void CaptureThread::Start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { Run(); });
}

void CaptureThread::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  mailbox_->Close();  // a producer waiting in deterministic mode lets go
  if (thread_.joinable()) thread_.join();
}

void CaptureThread::DeviceRemoved() { removed_ = true; }

void CaptureThread::DeviceArrived() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    arrived_ = true;
  }
  wake_.notify_all();
}

CaptureStatus CaptureThread::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

std::vector<CaptureStatus> CaptureThread::TakeChanges() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<CaptureStatus> out(changes_.begin(), changes_.end());
  changes_.clear();
  return out;
}

void CaptureThread::SetState(CameraState state, const std::string& detail) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state == status_.state && detail == status_.detail) return;  // a retry failing the same way
    if (state == CameraState::kReconnecting && status_.state == CameraState::kStreaming) ++status_.lost;
    if (state == CameraState::kStreaming) ++status_.opened;
    status_.state = state;
    status_.detail = detail;
    ++status_.generation;
    changes_.push_back(status_);
    if (changes_.size() > kMaxChanges) changes_.pop_front();
  }
  mailbox_->Poke();  // the pipeline thread looks at the new state now
}

bool CaptureThread::WaitBackoff(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stopping_ || arrived_; });
  arrived_ = false;
  return !stopping_;
}

bool CaptureThread::Stream(CaptureSource& source) {
  for (;;) {
    Result<DepthFrame> frame = source.Next();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) return false;
    }
    if (removed_.exchange(false)) {
      SetState(CameraState::kReconnecting, source.description() + ": the USB device was removed");
      return false;
    }
    if (!frame.ok() && source.ended()) {
      SetState(CameraState::kEnded, source.description() + ": the recording ended");
      return true;
    }
    if (!frame.ok()) {
      SetState(CameraState::kReconnecting, frame.status().ToString());
      return false;
    }
    uint64_t sequence = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sequence = ++status_.frames;
    }
    CapturedFrame item{std::move(*frame), std::chrono::steady_clock::now(), sequence};
    if (options_.deterministic) {
      if (!mailbox_->PutWaiting(std::move(item))) return false;
    } else {
      mailbox_->Offer(std::move(item));
    }
  }
}

void CaptureThread::Run() {
  ReconnectBackoff backoff(options_.reconnect_min_s, options_.reconnect_max_s);
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) break;
    }
    removed_ = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++status_.attempts;
    }
    Result<std::unique_ptr<CaptureSource>> source = opener_();
    if (source.ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        status_.fps = (*source)->fps();
      }
      SetState(CameraState::kStreaming, (*source)->description());
      backoff.Reset();
      const bool ended = Stream(**source);
      source->reset();    // closed before the wait, so a replugged device can reopen
      if (ended) return;  // state "ended": not reopened
    } else {
      const CameraState state =
          status().state == CameraState::kStarting ? CameraState::kStarting : CameraState::kReconnecting;
      SetState(state, source.status().ToString());
    }
    if (!WaitBackoff(backoff.Next())) break;
  }
  SetState(CameraState::kStopped, "stopped");
}

}  // namespace depthcap::daemon
