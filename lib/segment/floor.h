// The floor: a plane in the camera frame (mm), found by a deterministic RANSAC over
// the lower part of a depth image.
//
// Thread-safety: pure functions (the RANSAC uses its own fixed-seed generator).
#pragma once

#include "lib/core/depth_frame.h"

namespace depthcap {

// Height above the floor of a point P (mm) = dot(normal, P) + offset_mm; `normal` is a
// unit vector pointing up (normal.y > 0 in the camera frame).
struct FloorPlane {
  Point3 normal{0, 1, 0};
  float offset_mm = 0;
  bool valid = false;  // false = no floor known

  float HeightMm(const Point3& p) const { return normal.x * p.x + normal.y * p.y + normal.z * p.z + offset_mm; }
};

struct FloorSearchOptions {
  double lower_fraction = 0.5;        // search the lowest this share of image rows
  int grid_step_px = 0;               // sample every n-th pixel; 0 = width / 160 (at least 1)
  int iterations = 256;               // RANSAC hypotheses
  double inlier_mm = 40;              // |height| within this counts as on the plane
  double max_tilt_deg = 30;           // normal within this angle of the camera's up (+Y)
  double min_camera_height_mm = 300;  // the camera is at least this high above it
  double min_inlier_share = 0.05;     // of the sampled points
  double min_width_mm = 1000;         // the inliers must span this much in X ...
  double min_depth_span_mm = 250;     // ... and this much in Z
  uint32_t seed = 0x9E3779B9u;        // the generator's fixed seed
};

// The dominant near-horizontal plane of the lower image, refined by least squares on
// its inliers; valid == false when no plane is wide, deep and supported enough (e.g.
// frames whose background is already removed).
FloorPlane FindFloorPlane(const DepthFrame& frame, const FloorSearchOptions& options = {});

}  // namespace depthcap
