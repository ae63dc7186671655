// FrameMailbox: the one-slot hand-over from the capture thread to the pipeline.
//
// The camera is never blocked and nothing queues without bound: Offer() puts the
// newest frame in the slot; a frame still there unconsumed is replaced and counted as
// dropped. In deterministic replay PutWaiting() waits instead until the consumer took
// the previous frame, so every frame is processed (the source is a file stepped by
// us, never a live camera). Take() waits up to a time-out for a frame.
// Close() wakes every waiter; afterwards Offer/PutWaiting discard and Take returns
// nothing once the slot is empty.
//
// Thread-safety: any number of producers and consumers (the daemon has one of each).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

#include "lib/core/depth_frame.h"

namespace depthcap::daemon {

using SteadyTime = std::chrono::steady_clock::time_point;

struct CapturedFrame {
  DepthFrame frame;
  SteadyTime arrived;     // when the capture thread received it (steady clock)
  uint64_t sequence = 0;  // frames the capture thread received so far, this one included
};

class FrameMailbox {
 public:
  // Returns true when an unconsumed frame was replaced (a drop).
  bool Offer(CapturedFrame frame);
  // Waits until the slot is free (or the mailbox closes: the frame is discarded and
  // false returned).
  bool PutWaiting(CapturedFrame frame);
  // The frame in the slot, waiting up to `timeout`; nothing on time-out or close.
  std::optional<CapturedFrame> Take(std::chrono::milliseconds timeout);
  // Wakes a Take() early without a frame (a state change to look at).
  void Poke();
  void Close();

  uint64_t dropped() const;
  uint64_t offered() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<CapturedFrame> slot_;
  bool closed_ = false;
  bool poked_ = false;
  uint64_t dropped_ = 0;
  uint64_t offered_ = 0;
};

}  // namespace depthcap::daemon
