// ReconnectBackoff: the waits between attempts to reopen a lost camera: min_s, then
// doubling up to max_s; Reset() after a success. Never zero (no busy loop).
// Thread-safety: a plain value.
#pragma once

#include <algorithm>

namespace depthcap::daemon {

class ReconnectBackoff {
 public:
  ReconnectBackoff(double min_s, double max_s)
      : min_s_(std::max(0.01, min_s)), max_s_(std::max(min_s_, max_s)), next_s_(min_s_) {}
  // The wait before the next attempt, seconds; doubles the one after.
  double Next() {
    const double out = next_s_;
    next_s_ = std::min(max_s_, next_s_ * 2);
    return out;
  }
  void Reset() { next_s_ = min_s_; }

 private:
  double min_s_, max_s_, next_s_;
};

}  // namespace depthcap::daemon
