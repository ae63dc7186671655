#include "lib/segment/threshold.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace depthcap {
namespace {

// Prefix sums over the histogram (bin 0 excluded): count[i] and sum[i] cover bins
// 1..i-1, so any class mean is O(1).
// Every element is written once, so the arrays are not cleared first.
struct PrefixSums {
  size_t size;  // bins + 1
  std::unique_ptr<uint64_t[]> count;
  std::unique_ptr<uint64_t[]> depth_sum;

  explicit PrefixSums(const std::vector<uint32_t>& h)
      : size(h.size() + 1),
        count(std::make_unique_for_overwrite<uint64_t[]>(size)),
        depth_sum(std::make_unique_for_overwrite<uint64_t[]>(size)) {
    count[0] = depth_sum[0] = 0;
    for (size_t i = 0; i < h.size(); ++i) {
      const uint64_t n = i == 0 ? 0 : h[i];
      count[i + 1] = count[i] + n;
      depth_sum[i + 1] = depth_sum[i] + n * i;
    }
  }
  // Pixels in bins [lo, hi), clamped to the histogram.
  uint64_t Count(size_t lo, size_t hi) const { return count[Clamp(hi)] - count[Clamp(lo)]; }
  uint64_t Sum(size_t lo, size_t hi) const { return depth_sum[Clamp(hi)] - depth_sum[Clamp(lo)]; }
  double Mean(size_t lo, size_t hi) const {
    const uint64_t n = Count(lo, hi);
    return n == 0 ? 0.0 : static_cast<double>(Sum(lo, hi)) / static_cast<double>(n);
  }
  size_t Clamp(size_t i) const { return std::min(i, size - 1); }
};

// Highest mean density (pixels per mm) of a window of `width` bins within [lo, hi).
double PeakDensity(const PrefixSums& p, size_t lo, size_t hi, size_t width) {
  double peak = 0;
  for (size_t start = lo; start < hi; ++start) {
    const uint64_t n = p.Count(start, std::min(start + width, hi));
    peak = std::max(peak, static_cast<double>(n));
  }
  return peak / static_cast<double>(width);
}

}  // namespace

uint16_t IterativeThreshold(const std::vector<uint32_t>& histogram, double tolerance_mm, int max_iterations) {
  size_t lo = 0;
  size_t hi = 0;
  for (size_t i = 1; i < histogram.size(); ++i) {
    if (histogram[i] == 0) continue;
    if (lo == 0) lo = i;
    hi = i;
  }
  if (lo == 0) return 0;
  if (lo == hi) return static_cast<uint16_t>(lo);
  const PrefixSums p(histogram);
  double t = 0.5 * static_cast<double>(lo + hi);
  for (int it = 0; it < max_iterations; ++it) {
    const size_t split = static_cast<size_t>(std::floor(t)) + 1;  // near = bins < split
    const double u1 = p.Mean(1, split);
    const double u2 = p.Mean(split, histogram.size());
    const double next = 0.5 * (u1 + u2);
    const bool converged = std::fabs(next - t) <= tolerance_mm;
    t = next;
    if (converged) break;
  }
  t = std::clamp(t, static_cast<double>(lo), static_cast<double>(hi));
  return static_cast<uint16_t>(std::floor(t));
}

DepthSplit AnalyzeSplit(const std::vector<uint32_t>& histogram, uint16_t threshold_mm, int window_half_width_mm) {
  DepthSplit s;
  if (histogram.size() < 2) return s;
  const PrefixSums p(histogram);
  const size_t split = static_cast<size_t>(threshold_mm) + 1;
  const size_t end = histogram.size();
  s.near_count = p.Count(1, split);
  s.far_count = p.Count(split, end);
  s.near_mean_mm = p.Mean(1, split);
  s.far_mean_mm = p.Mean(split, end);
  if (s.near_count == 0 || s.far_count == 0) return s;
  const size_t half = static_cast<size_t>(window_half_width_mm);
  const size_t width = 2 * half + 1;
  const size_t valley_lo = split > half + 1 ? split - 1 - half : 1;
  const double valley = static_cast<double>(p.Count(valley_lo, valley_lo + width)) / static_cast<double>(width);
  const double near_peak = PeakDensity(p, 1, split, width);
  const double far_peak = PeakDensity(p, split, end, width);
  const double peak = std::min(near_peak, far_peak);
  s.valley_ratio = peak > 0 ? valley / peak : 0.0;
  return s;
}

}  // namespace depthcap
