// Pose beyond retrieval: the skeletons of several matched database frames averaged,
// refined per joint against the live morphological skeleton, and smoothed in time.
//
// All skeletons are in mm in the live camera frame (already retargeted onto the live
// person, retarget.h). "Root-relative" means relative to the torso joint.
//
// Thread-safety: pure functions; a PoseSmoother belongs to one thread.
#pragma once
#include <array>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"

namespace depthcap {

// The weighted mean of the joints of `skeletons` (weights >= 0, one per skeleton;
// all zero or empty inputs: a default Skeleton). Confidences are averaged the same
// way; pixels re-projected with k.
// REQUIRES: weights.size() == skeletons.size().
Skeleton AverageSkeletons(const std::vector<Skeleton>& skeletons, const std::vector<float>& weights,
                          const Intrinsics& k);

// Per joint, how far to trust the live skeleton over the retrieved one, in [0, 1]:
// `measured` for live joints of confidence >= 1, `inferred` for 0 < confidence < 1
// (live joints of confidence 0 are never used). Root-relative: the output joint is
//   out_torso + (r_j - r_torso) + w_j * ((l_j - l_torso - b_j) - (r_j - r_torso)),
// b_j = live_bias[j] (mm), the live skeleton's systematic offset from the true joint
// (a hand found at the fingertips, shoulders inset in the silhouette),
// out_torso = r_torso + w_torso (l_torso - r_torso), with w_j = 0 where the live
// root-relative joint is more than max_gap_mm from the retrieved one (a wrong live
// joint: a limb lost or swapped).
struct JointFusion {
  std::array<float, kJointCount> measured{};
  std::array<float, kJointCount> inferred{};
  std::array<Point3, kJointCount> live_bias{};  // mm, root-relative, camera axes
  float max_gap_mm = 250.0f;
};

Skeleton FuseRootRelative(const Skeleton& retrieved, const Skeleton& live, const JointFusion& fusion,
                          const Intrinsics& k);

// One frame's pose from what the matcher found (all retargeted onto the live person):
// the mean of the first top_motions skeletons of `top` (the best motions' aligned
// frames, by cost) and the first nearest_frames of `nearest` (the nearest database
// frames), then fused with `live` (the live morphological skeleton; null: none).
// Smoothing (smooth_alpha) is the caller's, with a PoseSmoother per person.
struct PoseRecipe {
  size_t top_motions = 1;
  size_t nearest_frames = 0;
  bool fuse = false;
  JointFusion fusion;
  float smooth_alpha = 1.0f;
};
Skeleton RefinePose(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest, const Skeleton* live,
                    const PoseRecipe& recipe, const Intrinsics& k);

// The recipe chosen on MSR Action3D's train subjects (s01 s03 s05 s07, leaving one
// subject out; `depthcap eval` prints it) for the matcher's features
// (MatchingFeatureSpec(), features.h): the daemon's default.
PoseRecipe LearnedPoseRecipe();

// Exponential smoothing of a skeleton stream: out = a * new + (1 - a) * previous
// out, per joint (the first frame, and the first after Reset, pass unchanged).
// alpha = 1: no smoothing. alpha is clamped to (0, 1].
class PoseSmoother {
 public:
  explicit PoseSmoother(float alpha) : alpha_(alpha) {}
  Skeleton Push(const Skeleton& s, const Intrinsics& k);
  void Reset() { has_ = false; }

 private:
  float alpha_;
  bool has_ = false;
  Skeleton last_;
};

}  // namespace depthcap
