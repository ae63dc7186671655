// Internal to lib/segment: the constants of SegmentPerson (segment.h) that were
// measured on recordings, not chosen per installation. Defaults are the measured
// values; change one only with `depthcap eval-segment` before and after
// (docs/accuracy.md). SegmenterOptions::tuning holds them.
#pragma once

#include <cstdint>

#include "lib/segment/components.h"
#include "lib/segment/floor.h"
#include "lib/segment/planarity.h"

namespace depthcap {

struct SegmenterTuning {
  // Person plausibility (beyond SegmenterOptions' minimum size).
  double max_plane_share = 0.8;             // regions one plane explains more of are flat
                                            // faces (furniture, doors), not people...
  double flat_face_min_fill = 0.55;         // ...when they also fill at least this share of
                                            // their bounding box: a person facing the camera
                                            // with arms spread is nearly one plane, but thin
  PlanarityOptions planarity{.planes = 2};  // the first plane for max_plane_share,
                                            // both for the furniture likeness
  double second_plane_allowance = 0.15;     // two planes explain this much more of a
                                            // person than one (arms, legs, torso)
  double max_box_fill = 0.78;               // regions filling more of their bounding box are
                                            // rectangles (furniture), not people
  // Eq. (1) and its validity check.
  double threshold_tolerance_mm = 0.5;
  double min_class_separation_mm = 700;  // u2 - u1 must exceed a person's depth extent
  double max_valley_ratio = 0.3;         // density at T / lower class peak (threshold.h)
  int valley_half_width_mm = 25;
  // Cleanup.
  double max_hole_fraction = 0.0008;  // of the image area (61 px at 320x240)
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
  int satellite_rounds = 3;  // a hand may touch only a rejoined forearm
  // Floor search, when SegmenterOptions gives no known floor.
  FloorSearchOptions floor_search;
  // Removed: height < this + per_m2 * (Z/1 m)^2 (60 mm at 3 m: Kinect v1 noise and
  // disparity steps leave floor pixels that far up, and they would join the feet to
  // the floor's remains).
  double floor_tolerance_mm = 15;
  double floor_tolerance_per_m2_mm = 5;
};

}  // namespace depthcap
