#include "app/depthcapd/mailbox.h"

#include <utility>

namespace depthcap::daemon {

bool FrameMailbox::Offer(CapturedFrame frame) {
  bool replaced = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return false;
    ++offered_;
    replaced = slot_.has_value();
    if (replaced) ++dropped_;
    slot_ = std::move(frame);
  }
  changed_.notify_all();
  return replaced;
}

bool FrameMailbox::PutWaiting(CapturedFrame frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return closed_ || !slot_.has_value(); });
  if (closed_) return false;
  ++offered_;
  slot_ = std::move(frame);
  lock.unlock();
  changed_.notify_all();
  return true;
}

std::optional<CapturedFrame> FrameMailbox::Take(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [this] { return closed_ || poked_ || slot_.has_value(); });
  poked_ = false;
  std::optional<CapturedFrame> out = std::move(slot_);
  slot_.reset();
  lock.unlock();
  if (out) changed_.notify_all();  // a PutWaiting producer may go on
  return out;
}

void FrameMailbox::Poke() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    poked_ = true;
  }
  changed_.notify_all();
}

void FrameMailbox::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

uint64_t FrameMailbox::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

uint64_t FrameMailbox::offered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return offered_;
}

}  // namespace depthcap::daemon
