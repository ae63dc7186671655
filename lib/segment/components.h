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

// The largest depth step, mm, that `c` still counts as continuous between two pixels
// whose larger depth is larger_mm (the rule LabelDepthRegions joins neighbours by).
uint16_t ContinuityStepMm(const DepthContinuity& c, uint16_t larger_mm);

struct Region {
  size_t pixel_count = 0;
  int min_u = 0, min_v = 0, max_u = 0, max_v = 0;  // bounding box, inclusive, pixels
  double depth_sum_mm = 0;                         // over the region's pixels
  double MeanDepthMm() const { return pixel_count ? depth_sum_mm / static_cast<double>(pixel_count) : 0; }
};

// The labels of a box of the frame that holds every candidate (so every region):
// the work follows the candidates, not the image. Pixels outside the box are no
// candidate.
struct RegionLabels {
  int min_u = 0, min_v = 0, max_u = -1, max_v = -1;  // the box, inclusive, pixels; empty when min > max
  std::vector<int32_t> label;  // per pixel of the box, row-major: region index, or -1 = not a candidate
  std::vector<Region> regions;

  bool Holds(int u, int v) const { return u >= min_u && u <= max_u && v >= min_v && v <= max_v; }
  // Index into `label` of pixel (u, v); REQUIRES Holds(u, v).
  size_t index(int u, int v) const {
    return static_cast<size_t>(v - min_v) * static_cast<size_t>(max_u - min_u + 1) + static_cast<size_t>(u - min_u);
  }
  // The region index of pixel (u, v) of the frame, -1 for none.
  int32_t at(int u, int v) const { return Holds(u, v) ? label[index(u, v)] : -1; }
};

// REQUIRES: candidate has the frame's size; candidate pixels have depth > 0; `box`
// (only its box is read) holds every candidate pixel.
RegionLabels LabelDepthRegions(const DepthFrame& frame, const Mask& candidate, const DepthContinuity& continuity,
                               const Region& box);

// Sets the pixels of 4-connected unset regions of `mask` that do not touch the
// bounding box [min_u, max_u] x [min_v, max_v] border and have at most max_hole_px
// pixels. Returns the number of pixels set. Works on the rows' runs of unset pixels
// (union-find over runs that share a column), so its cost follows the runs, not the
// box's pixels.
size_t FillSmallHoles(Mask& mask, int min_u, int min_v, int max_u, int max_v, size_t max_hole_px);

}  // namespace depthcap
