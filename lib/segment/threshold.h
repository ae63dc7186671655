// Eq. (1) of the paper: the iterative (isodata / Ridler-Calvard) depth threshold, on a
// depth histogram, and the statistics that tell whether its split separates a person
// from a background at all.
//
// Histograms here are indexed by depth in millimetres (bin i counts pixels of depth i
// mm); bin 0 (no reading) is always ignored. Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

namespace depthcap {

// Eq. (1): T0 = (min + max) / 2 over the non-empty bins; near class = depths <= T, far
// class = depths > T, with means u1, u2; T = (u1 + u2) / 2; repeated until T moves by
// at most `tolerance_mm` or after `max_iterations`. Returns floor(T) in mm, so
// "near" means depth <= the returned value. Returns 0 when no bin other than 0 has a
// sample; returns the value itself when all samples share one depth.
uint16_t IterativeThreshold(const std::vector<uint32_t>& histogram, double tolerance_mm = 0.5, int max_iterations = 64);

// The two classes of a split at `threshold_mm` and the histogram's density there.
struct DepthSplit {
  uint64_t near_count = 0;  // pixels with 0 < depth <= threshold
  uint64_t far_count = 0;   // pixels with depth > threshold
  double near_mean_mm = 0;  // u1 (0 when near_count == 0)
  double far_mean_mm = 0;   // u2 (0 when far_count == 0)
  // Mean pixels per mm within +-window of the threshold, divided by the lower of the
  // two classes' peak densities (same window, sliding): near 0 = an empty gap at T,
  // about 1 or more = no valley (T cuts through a populated range).
  double valley_ratio = 0;
};

// REQUIRES: window_half_width_mm >= 0.
DepthSplit AnalyzeSplit(const std::vector<uint32_t>& histogram, uint16_t threshold_mm, int window_half_width_mm);

}  // namespace depthcap
