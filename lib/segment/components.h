// Connected regions of a depth image: 8-connected pixels of a candidate mask whose
// depths are continuous, and filling small holes inside a region.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"

namespace depthcap {

// Two 8-neighbours belong together when both are candidates and their depths differ
// by at most base_mm + per_m2_mm * (Z / 1 m)^2, Z the larger depth (Kinect noise grows
// with Z^2). An arm in front of the chest stays joined through the shoulder; a box in
// front of the person is split off.
struct DepthContinuity {
  double base_mm = 50;
  double per_m2_mm = 12;
};

struct Region {
  size_t pixel_count = 0;
  int min_u = 0, min_v = 0, max_u = 0, max_v = 0;  // bounding box, inclusive, pixels
  double depth_sum_mm = 0;                         // over the region's pixels
  double MeanDepthMm() const { return pixel_count ? depth_sum_mm / static_cast<double>(pixel_count) : 0; }
};

struct RegionLabels {
  std::vector<int32_t> label;  // per pixel: region index, or -1 = not a candidate
  std::vector<Region> regions;
};

// REQUIRES: candidate has the frame's size; candidate pixels have depth > 0.
RegionLabels LabelDepthRegions(const DepthFrame& frame, const Mask& candidate, const DepthContinuity& continuity);

// The box holding every region's box (only the box is set); empty (min > max) for
// none.
Region BoundingBox(const std::vector<Region>& regions);

// Sets the pixels of 4-connected unset regions of `mask` that do not touch the
// bounding box [min_u, max_u] x [min_v, max_v] border and have at most max_hole_px
// pixels. Returns the number of pixels set.
size_t FillSmallHoles(Mask& mask, int min_u, int min_v, int max_u, int max_v, size_t max_hole_px);

}  // namespace depthcap
