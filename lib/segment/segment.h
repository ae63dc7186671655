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
//      one flat face (DominantPlaneShare <= max_plane_share) and not
//      spanning the image from its left to its right border (a wall).
//   4. Small regions split off from it (a hand behind its own shadow, a hand held
//      toward the camera touching it from in front) rejoin it;
//      holes inside it of at most max_hole_fraction of the image are filled.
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
  double max_plane_share = 0.8;        // regions one plane explains more of are flat
                                       // faces (furniture, doors), not people...
  double flat_face_min_fill = 0.55;    // ...when they also fill at least this share of
                                       // their bounding box: a person facing the camera
                                       // with arms spread is nearly one plane, but thin
  PlanarityOptions planarity{.planes = 2};  // the first plane for max_plane_share,
                                            // both for the furniture likeness
  double second_plane_allowance = 0.15;  // two planes explain this much more of a
                                         // person than one (arms, legs, torso)
  double max_box_fill = 0.78;          // regions filling more of their bounding box are
                                       // rectangles (furniture), not people
  // Eq. (1) and its validity check.
  double threshold_tolerance_mm = 0.5;
  double min_class_separation_mm = 700;  // u2 - u1 must exceed a person's depth extent
  double max_valley_ratio = 0.3;         // density at T / lower class peak (threshold.h)
  int valley_half_width_mm = 25;
  // Cleanup.
  double max_hole_fraction = 0.0008;     // of the image area (61 px at 320x240)
  uint16_t far_plane_mm = 0;             // 0 = none; deeper pixels are background
  DepthContinuity continuity;
  // Small regions cut off from the person (a hand behind its own shadow) rejoin it
  // when inside its bounding box grown by this margin, at most this share of its
  // size, and from `nearer` in front of to `farther` behind its mean depth.
  int satellite_margin_px = 4;
  double satellite_max_share = 0.3;
  double satellite_nearer_mm = 500;
  double satellite_farther_mm = 250;
  // Regions touching the person (or its satellites) from in front rejoin it too (a
  // hand held toward the camera, cut off by its depth step or a shadow band): within
  // satellite_gap_fraction of the image width of a kept pixel, at most
  // satellite_max_share of its size and satellite_max_extent_mm across, and on
  // average 0 to satellite_nearer_mm nearer than the nearest kept pixel there.
  double satellite_gap_fraction = 0.025;  // 16 px at 640, 8 px at 320
  double satellite_max_extent_mm = 600;
  int satellite_rounds = 3;               // a hand may touch only a rejoined forearm
  // Floor.
  bool remove_floor = true;
  FloorPlane known_floor;                 // used when valid; else searched for
  FloorSearchOptions floor_search;
  // Removed: height < this + per_m2 * (Z/1 m)^2 (60 mm at 3 m: Kinect v1 noise and
  // disparity steps leave floor pixels that far up, and they would join the feet to
  // the floor's remains).
  double floor_tolerance_mm = 15;
  double floor_tolerance_per_m2_mm = 5;
};

struct Segmentation {
  Mask mask;                 // the frame's size; 1 = the person
  PersonStats stats;
  uint16_t threshold_mm = 0; // eq. (1)'s T on the floor-free histogram (0: no pixels)
  bool background_split = false;  // whether the person came from eq. (1)'s near class
  bool floor_removed = false;
  FloorPlane floor;          // the plane used (valid == floor_removed)
  DepthSplit split;          // the classes at T, for diagnostics
  double plane_share = 0;    // the person region's DominantPlaneShare, for diagnostics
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
