// Frame sources for the daemon tests: a counted number of frames, then the end
// (NotFound, as an .oni's end; ended() when it plays a recording), optionally failing to open after a number of opens
// or while unplugged.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "app/depthcapd/capture.h"

namespace depthcap::testing {

struct FakeCamera {
  size_t frames_per_open = 5;       // then "end of stream"
  bool recording = false;           // true: ended() at the end (an .oni without repeat)
  size_t opens_allowed = 1000;      // later opens fail (NotFound)
  int stuck_open_ms = 0;            // > 0: opens after the allowed ones hang this long first
                                    // (a driver stuck in open), then fail
  std::atomic<bool> plugged{true};  // false: every open fails (NotFound), counted
  DepthFrame frame;                 // delivered every time, numbered 1, 2, ...
  std::atomic<size_t> opens{0};
};

daemon::SourceOpener FakeOpener(std::shared_ptr<FakeCamera> camera);

}  // namespace depthcap::testing
