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
//      the body itself), or when the near class holds no person (furniture nearer
//      than the person), every remaining pixel is a candidate.
//   3. Candidates are grouped into 8-connected, depth-continuous regions
//      (components.h); the person is the largest region (preferring those not cut
//      by the image's left or right border) that is person-sized
//      (>= min_person_pixels, metric height >= min_person_height_mm) and not a
//      rectangle (covering at most max_box_fill of its bounding box), not mostly
//      one flat face (its one-plane share <= max_plane_share) and not
//      spanning the image from its left to its right border (a wall).
//   4. Small regions split off from it (a hand behind its own shadow, a hand held
//      toward the camera touching it from in front) rejoin it;
//      holes inside it of at most max_hole_fraction of the image are filled.
//
// The names above are fields of SegmenterOptions (what an installation sets) or of
// its `tuning` (SegmenterTuning, segment_tuning.h: constants measured on recordings).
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
#include "lib/segment/planarity.h"
#include "lib/segment/segment_tuning.h"
#include "lib/segment/threshold.h"

namespace depthcap {

struct PersonStats {
  size_t pixel_count = 0;
  int min_u = 0, min_v = 0, max_u = 0, max_v = 0;  // bounding box, inclusive, pixels
  Point2 centroid_px;                              // mean pixel of the mask
  uint16_t median_depth_mm = 0;                    // over mask pixels with a reading
  Point3 centroid_mm;                              // mean 3D point of those pixels, mm
};

// What an installation may set: the scene the camera sees and the smallest person it
// is to report. Everything else is measured tuning (segment_tuning.h), in `tuning`.
struct SegmenterOptions {
  uint16_t far_plane_mm = 0;          // 0 = none; deeper pixels are background
  bool remove_floor = true;           // step 1; false: floor pixels stay candidates
  FloorPlane known_floor;             // used when valid; else searched for
  size_t min_person_pixels = 150;     // fewer: NotFound
  double min_person_height_mm = 600;  // bounding-box height at the mean depth
  SegmenterTuning tuning;             // measured constants; the defaults are the measured values
};

struct Segmentation {
  Mask mask;  // the frame's size; 1 = the person
  PersonStats stats;
  uint16_t threshold_mm = 0;      // eq. (1)'s T on the floor-free histogram (0: no pixels)
  bool background_split = false;  // whether the person came from eq. (1)'s near class
  bool floor_removed = false;
  FloorPlane floor;        // the plane used (valid == floor_removed)
  DepthSplit split;        // the classes at T, for diagnostics
  double plane_share = 0;  // the person region's one-plane share (PlaneShares), for diagnostics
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
