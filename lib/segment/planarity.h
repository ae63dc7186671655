// How much of a region one plane explains: furniture, doors and walls are mostly one
// flat face; a person is not.
//
// Thread-safety: pure function (fixed-seed generator of its own).
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/segment/components.h"

namespace depthcap {

struct PlanarityOptions {
  int max_points = 600;  // the region is subsampled to about this many points
  int planes = 1;        // how many planes may explain the region
  int hypotheses = 24;   // RANSAC planes per plane, each through 3 nearby points
  double base_mm = 12;   // a point is on the plane within base + per_m2 * (Z/1 m)^2
  double per_m2_mm = 4;  // (about 3 sigma of Kinect v1 noise with quantisation)
  uint32_t seed = 0x2545F491u;
};

// Shares (0..1) of region `region`'s pixels within tolerance of the region's
// dominant planes, found one after the other, each on the pixels the earlier ones
// leave (two planes cover a box's front and side, or two boxes). Element k is the
// share the first k + 1 planes explain together (non-decreasing); options.planes
// elements, all 0 for regions of fewer than 3 pixels with depth.
// REQUIRES: region < labels.regions.size().
std::vector<double> PlaneShares(const DepthFrame& frame, const RegionLabels& labels, size_t region,
                                const PlanarityOptions& options = {});

}  // namespace depthcap
