// LatencyStats: per-frame durations (capture -> send and its parts), summarised as
// median / p99 / max for the --stats report and the log. Keeps at most
// kMaxSamples samples (the first ones; a day at 30 fps is 2.6 M).
// Thread-safety: one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace depthcap::daemon {

class LatencyStats {
 public:
  static constexpr size_t kMaxSamples = 1 << 20;
  void Add(int64_t us);
  size_t count() const { return samples_.size(); }
  // The q-quantile (0..1) in microseconds, nearest rank; 0 when empty.
  int64_t Quantile(double q) const;
  // "median 4.1 ms, p99 9.8 ms, max 12.0 ms over 300 frames".
  std::string Summary() const;

 private:
  std::vector<int64_t> samples_;
};

}  // namespace depthcap::daemon
