#include "app/depthcapd/latency.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace depthcap::daemon {

void LatencyStats::Add(int64_t us) {
  if (samples_.size() < kMaxSamples) samples_.push_back(us);
}

int64_t LatencyStats::Quantile(double q) const {
  if (samples_.empty()) return 0;
  std::vector<int64_t> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size()));
  const size_t i = static_cast<size_t>(std::max(1.0, rank)) - 1;
  return sorted[std::min(i, sorted.size() - 1)];
}

std::string LatencyStats::Summary() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "median %.2f ms, p99 %.2f ms, max %.2f ms over %zu frames",
                static_cast<double>(Quantile(0.5)) / 1000.0, static_cast<double>(Quantile(0.99)) / 1000.0,
                static_cast<double>(Quantile(1.0)) / 1000.0, samples_.size());
  return buf;
}

}  // namespace depthcap::daemon
