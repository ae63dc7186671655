// The per-pixel joint estimator's inference: a frame's person pixels on a stride, each
// walked down every tree, their leaves' votes (pixel's 3D point + offset) gathered per
// joint, and each joint placed by an integer mean shift over its votes. All integer
// and fixed point: the same skeleton on every machine.
//
// Thread-safety: pure functions (a Forest is read only).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/forest/forest.h"
#include "lib/forest/patch.h"

namespace depthcap::forest {

// A 3D point in whole mm.
struct IntPoint3 {
  int32_t x = 0, y = 0, z = 0;
  friend bool operator==(const IntPoint3&, const IntPoint3&) = default;
};

// The intrinsics in fixed point: principal point Q8 pixels, 1/f Q24 per pixel.
struct FixedCamera {
  int64_t cx_q8 = 0, cy_q8 = 0;
  int64_t inv_fx_q24 = 0, inv_fy_q24 = 0;

  // REQUIRES: k.fx, k.fy > 0.
  explicit FixedCamera(const Intrinsics& k);
  // The 3D point of pixel (u, v) at depth z_mm, rounded to mm (depth_frame.h's
  // X = (u - cx) Z / fx, Y = (cy - v) Z / fy).
  IntPoint3 Lift(int u, int v, int32_t z_mm) const;
};

// Per-joint defaults, by Joint: head, neck, torso, left shoulder, elbow, hand, right
// shoulder, elbow, hand, left hip, knee, foot, right hip, knee, foot (docs/forest.md
// has the sweeps that chose them).
inline constexpr std::array<int32_t, kJointCount> kDefaultJointVoteRadiusMm{0,   0, 250, 0,   150, 150, 0,  150,
                                                                            150, 0, 250, 300, 0,   250, 300};
inline constexpr std::array<int32_t, kJointCount> kDefaultMaxBoneMm{0,   0, 0,   0,   320, 420, 0,  320,
                                                                    420, 0, 640, 540, 0,   640, 540};

// The joints the front cue (FrontCue) favours by default: the hands.
inline constexpr std::array<bool, kJointCount> kDefaultFrontCueJoints{
    false, false, false, false, false, true, false, false, true, false, false, false, false, false, false};

// Raised whenever EstimateSkeleton gives other skeletons for the same model and
// frame (its defaults or its arithmetic): a database stores it with its model
// (lib/store), since its frames' live skeletons were made by this inference.
// 1: one mean shift per joint; 2: per-joint vote radii and bone-bounded candidates;
// 3: the hands' candidates near the person's front-most points favoured (FrontCue).
inline constexpr int kInferenceVersion = 3;

// The oldest inference InferenceOptions still reproduces: a database whose live
// skeletons it made keeps working after an upgrade (lib/store reads its inference
// from the joint model's format).
inline constexpr int kOldestInference = 2;

// A hand reaching toward the camera covers few pixels, and the body's many votes
// place it hanging; the person's points nearest the camera mark where it may be
// instead (docs/forest.md, "A hand reaching forward"). The person's `points` stride
// points nearest the camera, each at least min_ahead_mm nearer than the torso and
// farther than separation_mm from those taken before it, are the front points; a
// candidate mode of a `joints` joint within radius_mm of one has its support
// multiplied by support_factor before the joint chooses among its candidates (a joint
// has candidates only while bounded: its bone bound set and its parent placed). The
// torso must be placed for any of it.
struct FrontCue {
  int points = 2;  // 0: no cue
  int32_t min_ahead_mm = 150;
  int32_t separation_mm = 200;
  int32_t radius_mm = 150;
  int32_t support_factor = 4;
  std::array<bool, kJointCount> joints = kDefaultFrontCueJoints;  // by Joint
  friend bool operator==(const FrontCue&, const FrontCue&) = default;
};

struct EstimatorOptions {
  int target_pixels = 250;   // about this many person pixels vote (the stride follows)
  int vote_radius_mm = 200;  // longer votes are dropped (Girshick et al.'s lambda)
  // Per joint (by Joint), the radius replacing vote_radius_mm for that joint's votes;
  // 0: vote_radius_mm. The hands and elbows vote only from near, the torso, knees
  // and feet from farther.
  std::array<int32_t, kJointCount> joint_vote_radius_mm = kDefaultJointVoteRadiusMm;
  // Where a joint's mean shift starts: the weighted mean of the votes in the cube
  // cell of edge 2^seed_cell_bits mm (a grid from the camera's origin) holding the
  // most vote weight; 0: the weighted mean of all its votes.
  int seed_cell_bits = 9;  // 512 mm
  // Votes are first gathered into cube cells of edge 2^gather_cell_bits mm, each cell
  // one vote at its weighted mean with their total weight, so the mean shift visits
  // cells, not votes; 0: every vote.
  int gather_cell_bits = 5;  // 32 mm
  // The mean shift's flat windows, radius mm, one per iteration after the start;
  // 0 ends the list.
  std::array<int32_t, 8> windows_mm{400, 200, 100, 0, 0, 0, 0, 0};
  // A joint with a bone bound (max_bone_mm) whose parent (BoneParent) was placed: the
  // mean shift runs from the `candidates` seed cells of most weight (1..kMaxCandidates),
  // each ending at a mode with its support (the vote weight within the last window),
  // and the joint takes the best-supported mode within the bound of its parent; when
  // none is, the best-supported mode pulled along the bone to the bound. Other joints:
  // one mean shift, from the heaviest seed cell.
  int candidates = 3;
  // Per joint (by Joint), the longest distance from its BoneParent, mm; 0: no bound.
  // By default the elbows, hands, knees and feet (about the 99th percentile of the
  // training subjects' bones, MSR Action3D's skeletons).
  std::array<int32_t, kJointCount> max_bone_mm = kDefaultMaxBoneMm;
  FrontCue front;
  friend bool operator==(const EstimatorOptions&, const EstimatorOptions&) = default;
};

inline constexpr int kMaxCandidates = 8;

// The options that give inference `inference`'s skeletons: the defaults for
// kInferenceVersion; for 2 the defaults without the front cue (front.points 0).
// REQUIRES: kOldestInference <= inference <= kInferenceVersion.
EstimatorOptions InferenceOptions(int inference);

// The joint a bone bound measures from: elbow -> shoulder, hand -> elbow, knee -> hip,
// foot -> knee, shoulders -> neck, hips -> torso; the head, the neck and the torso are
// their own (no bound). Always a joint of lower index, so joints placed in order have it.
Joint BoneParent(Joint j);

// What the estimator did on one frame, for benchmarks and tests.
struct EstimateStats {
  int stride = 0;
  int pixels = 0;  // pixels that voted
  long votes = 0;  // votes kept, all joints
};

// The skeleton of the person in `frame` (mask = 1). Joints without a vote get the
// person's mean point and confidence 0; the others confidence 1. NotFound when the
// mask holds no pixel with depth; InvalidArgument when the mask's size differs.
Result<Skeleton> EstimateSkeleton(const Forest& forest, const DepthFrame& frame, const Mask& mask,
                                  const EstimatorOptions& options = {}, EstimateStats* stats = nullptr);

// The front points (FrontCue) among `points` (the person's voting pixels' 3D
// points), nearest the camera first; on equal depth the earlier point.
std::vector<IntPoint3> FrontPoints(const std::vector<IntPoint3>& points, const IntPoint3& torso, const FrontCue& cue);

// The stride for `pixels` person pixels: the smallest s >= 1 with pixels / s^2 <=
// target (pixels on the image grid u % s == 0, v % s == 0 vote).
int VoteStride(long pixels, int target);

}  // namespace depthcap::forest
