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
// Per body part (SilhouetteFit::part), the same with only that part's points: the
// limbs' costs apart, so each part of the pose can follow the candidates whose
// that part agrees (the silhouette term is the whole person's, added to each).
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
  int cover_stride = 2;  // the person's cells taken every this many in each direction (cost / stride^2)
  // The feet and the knee-to-foot bones among the points (false: left out, where the
  // segmentation cuts the feet off with the floor; they still explain cells).
  bool lower_legs = true;
};

enum class BodyPart : int { kTrunk = 0, kLeftArm, kRightArm, kLeftLeg, kRightLeg };
inline constexpr size_t kBodyPartCount = 5;
// Head, neck, torso, shoulders and hips: the trunk; elbows and hands: the arms; knees
// and feet: the legs.
BodyPart PartOf(Joint j);

struct SilhouetteFit {
  float points = 0;                          // mm, the mean point cost
  float cover = 0;                           // mm, the mean cost of the person's cells
  std::array<float, kBodyPartCount> part{};  // mm, per part: its points' mean + cover
  float total() const { return points + cover; }
};

// The costs above; all 0 for an empty view.
SilhouetteFit FitSilhouette(const Skeleton& s, const PersonView& view, const Intrinsics& k,
                            const SilhouetteParams& params = {});
inline float SilhouetteCost(const Skeleton& s, const PersonView& view, const Intrinsics& k,
                            const SilhouetteParams& params = {}) {
  return FitSilhouette(s, view, k, params).total();
}

// Per candidate of `fits` and per joint: exp(-(cost - lowest cost) / tau_mm), the
// cost being the candidate's total, or with per_part the total of the joint's part,
// so the best-agreeing candidate weighs 1. tau_mm <= 0: all 1.
using JointWeights = std::array<float, kJointCount>;
std::vector<JointWeights> SilhouetteWeights(const std::vector<SilhouetteFit>& fits, float tau_mm, bool per_part);

}  // namespace depthcap
