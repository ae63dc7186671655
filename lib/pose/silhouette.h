// How well a candidate pose agrees with what the camera sees of the live person, so
// the pooled candidates of a frame can be weighted towards those that explain the
// silhouette and its depth (RefinePose, refine.h).
//
// PersonView: the person on a grid of cells, one per `step` x `step` pixels (cell
// (cu, cv) samples pixel (step*cu, step*cv)), cropped to the person's cells plus a
// margin. Per cell: the person's depth there (mm; 0 = not the person) and the
// 3-4 chamfer distance to the nearest person cell (thirds of a cell, saturating at
// 255; 0 on the person).
//
// SilhouetteCost of a skeleton (mm, camera frame; pixels from the frame's
// intrinsics k), the sum of two means:
//   * its points (the joints but the torso, and bone_samples points inside each
//     bone): how far outside the silhouette each projects (mm at the point's depth),
//     or, where it projects onto the person, how far it lies in front of the surface
//     seen there beyond front_tolerance_mm (a limb held out where the camera sees
//     the body behind it); each point's cost capped at cap_mm;
//   * the person's cells (every cover_stride-th in each direction): how far each
//     lies from the nearest projected bone beyond cover_radius_mm (mm at the cell's
//     depth; a raised arm the pose does not raise), capped at cap_mm.
// Points behind the surface cost nothing (the body hides them).
//
// Thread-safety: pure functions.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"

namespace depthcap {

struct PersonView {
  int step = 1;      // pixels per cell side
  int origin_u = 0;  // the crop's first cell, in cells of the whole frame
  int origin_v = 0;
  int width = 0;  // the crop, cells
  int height = 0;
  std::vector<uint16_t> depth_mm;  // per crop cell, row-major; 0: not the person
  std::vector<uint8_t> outside;    // per crop cell: chamfer distance, thirds of a cell
  // Per crop row: its first and last person cell (first > last: none), so the cover
  // term visits the person's cells only; without them (a view made by hand), every
  // cell is visited.
  std::vector<int> row_first, row_last;

  bool empty() const { return width <= 0 || height <= 0; }
};

// The cell size, pixels, for frames `frame_width` wide: one cell per 1/160 of the width
// (2 pixels at 320x240, 4 at 640x480), the cells the silhouette weights were chosen on
// (depthcap eval, MSR Action3D at 320x240).
constexpr int ViewStepFor(int frame_width) { return frame_width >= 320 ? frame_width / 160 : 1; }

// The person of `mask` (same size as `frame`) at 1/step resolution (step >= 1;
// depth from `frame`, person pixels without a reading are not the person). An empty
// view when the mask holds no person pixel with a reading, or is not the frame's size.
PersonView ViewPerson(const DepthFrame& frame, const Mask& mask, int step);

// A view from cells already sampled (depth_mm: width * height cells, row-major,
// origin in cells of the frame; 0 = not the person): the crop grown by the margin and
// the chamfer distances computed. What ViewPerson builds, from stored cells.
PersonView ViewFromCells(int step, int origin_u, int origin_v, int width, int height, std::vector<uint16_t> depth_mm);

// The tight crop of `view`'s person cells (for storing; ViewFromCells restores it).
struct PersonCells {
  int origin_u = 0, origin_v = 0, width = 0, height = 0;
  std::vector<uint16_t> depth_mm;
};
PersonCells CellsOf(const PersonView& view);

struct SilhouetteParams {
  float front_tolerance_mm = 100.0f;
  float cover_radius_mm = 100.0f;
  float cap_mm = 300.0f;
  int bone_samples = 3;
  // The person's cells taken every this many in each direction (cost / stride^2). 6
  // (every 12th pixel at 320x240) poses the default split as 2 did at 0.45 of the pose's
  // instructions (docs/accuracy.md, "The cover term's sampling").
  int cover_stride = 6;
  // The feet and the knee-to-foot bones among the points (false: left out, where the
  // segmentation cuts the feet off with the floor; they still explain cells).
  bool lower_legs = true;
};

struct SilhouetteFit {
  float points = 0;  // mm, the mean point cost
  float cover = 0;   // mm, the mean cost of the person's cells
  float total() const { return points + cover; }
};

// The costs above; all 0 for an empty view.
SilhouetteFit FitSilhouette(const Skeleton& s, const PersonView& view, const Intrinsics& k,
                            const SilhouetteParams& params = {});
inline float SilhouetteCost(const Skeleton& s, const PersonView& view, const Intrinsics& k,
                            const SilhouetteParams& params = {}) {
  return FitSilhouette(s, view, k, params).total();
}

// One of the points FitSilhouette's point term is the mean over: a joint (from == to)
// or a sample inside the bone from -> to.
struct SilhouettePoint {
  Point3 position;  // mm, camera frame
  Joint from = Joint::kTorso, to = Joint::kTorso;
};
// The points of `s` with `params`: the joints but the torso, in joint order, then
// params.bone_samples points evenly inside each bone, from its first joint on; the
// feet and the knee-to-foot bones only with params.lower_legs.
std::vector<SilhouettePoint> SilhouettePoints(const Skeleton& s, const SilhouetteParams& params);
// One point's cost, mm (FitSilhouette's point term is their mean): how far outside the
// person of the (non-empty) view it projects, else how far in front of the surface
// seen there beyond params.front_tolerance_mm; at most params.cap_mm, which is also
// the cost of a point behind the camera. REQUIRES: k.fx > 0.
float SilhouettePointCost(const Point3& p, const PersonView& view, const Intrinsics& k, const SilhouetteParams& params);

// Per candidate of `fits` and per joint: exp(-(total - lowest total) / tau_mm), so the
// best-agreeing candidate weighs 1 in every joint. tau_mm <= 0: all 1.
using JointWeights = std::array<float, kJointCount>;
std::vector<JointWeights> SilhouetteWeights(const std::vector<SilhouetteFit>& fits, float tau_mm);

}  // namespace depthcap
