// Background removal: the person's mask in a depth frame (paper eq. (1) and cleanup).
//
//   1. Floor: a known floor plane, or one found by RANSAC (floor.h); pixels less than
//      floor_tolerance_mm(Z) above it (or below it) are removed. Pixels beyond
//      far_plane_mm are removed too.
//   2. Eq. (1), the iterative threshold, on the 1 mm depth histogram of what is left.
//      The split is used only when it separates a person from a background: the class
//      means lie at least min_class_separation_mm apart (more than a person's depth
//      extent) and the histogram has a valley at T (valley_ratio <= max_valley_ratio).
//      Otherwise (e.g. frames whose background is already gone: the split would cut
//      the body itself) every remaining pixel is a candidate.
//   3. Candidates are grouped into 8-connected, depth-continuous regions
//      (components.h); the person is the largest region that is person-sized
//      (>= min_person_pixels, metric height >= min_person_height_mm).
//   4. Holes inside it of at most max_hole_fraction of the image are filled.
//
// Cost: a few passes over the frame, no allocation beyond frame-sized buffers; meant
// for every frame at 30 fps on a Raspberry Pi-class core (see bench/segment_bench.cc).
// Thread-safety: pure function; concurrent calls on different frames are safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/status.h"
#include "lib/segment/components.h"
#include "lib/segment/floor.h"
#include "lib/segment/threshold.h"

namespace depthcap {

struct PersonStats {
  size_t pixel_count = 0;
  int min_u = 0, min_v = 0, max_u = 0, max_v = 0;  // bounding box, inclusive, pixels
  Point2 centroid_px;                              // mean pixel of the mask
  uint16_t median_depth_mm = 0;                    // over mask pixels with a reading
  Point3 centroid_mm;                              // mean 3D point of those pixels, mm
};

struct SegmenterOptions {
  // Person plausibility.
  size_t min_person_pixels = 150;      // fewer: NotFound
  double min_person_height_mm = 600;   // bounding-box height at the mean depth
  // Eq. (1) and its validity check.
  double threshold_tolerance_mm = 0.5;
  double min_class_separation_mm = 700;  // u2 - u1 must exceed a person's depth extent
  double max_valley_ratio = 0.3;         // density at T / lower class peak (threshold.h)
  int valley_half_width_mm = 25;
  // Cleanup.
  double max_hole_fraction = 0.0008;     // of the image area (61 px at 320x240)
  uint16_t far_plane_mm = 0;             // 0 = none; deeper pixels are background
  DepthContinuity continuity;
  // Floor.
  bool remove_floor = true;
  FloorPlane known_floor;                 // used when valid; else searched for
  FloorSearchOptions floor_search;
  double floor_tolerance_mm = 25;         // removed: height < this + per_m2 * (Z/1 m)^2
  double floor_tolerance_per_m2_mm = 4;
};

struct Segmentation {
  Mask mask;                 // the frame's size; 1 = the person
  PersonStats stats;
  uint16_t threshold_mm = 0; // eq. (1)'s T on the floor-free histogram (0: no pixels)
  bool background_split = false;  // whether eq. (1)'s split was used (else all pixels)
  bool floor_removed = false;
  FloorPlane floor;          // the plane used (valid == floor_removed)
  DepthSplit split;          // the classes at T, for diagnostics
};

// The person in `frame`. NotFound when no person-sized region is present (including
// empty and all-zero frames); never crashes on any frame (1x1, constant depth, ...).
Result<Segmentation> SegmentPerson(const DepthFrame& frame, const SegmenterOptions& options = {});

// Eq. (1) applied literally, as the paper has it: the near class of the iterative
// threshold over all non-zero pixels, with no floor removal, validity check or
// cleanup. For baselines and tests.
Mask BareThresholdMask(const DepthFrame& frame);

// The 1 mm depth histogram of the pixels set in `keep` (all non-zero pixels when
// `keep` is null); size = deepest such depth + 1 (at least 1).
std::vector<uint32_t> DepthHistogram(const DepthFrame& frame, const Mask* keep = nullptr);

}  // namespace depthcap
