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
//   out_torso + (r_j - r_torso) + w_j * ((l_j - l_torso) - (r_j - r_torso)),
// out_torso = r_torso + w_torso (l_torso - r_torso), with w_j = 0 where the live
// root-relative joint is more than max_gap_mm from the retrieved one (a wrong live
// joint: a limb lost or swapped).
struct JointFusion {
  std::array<float, kJointCount> measured{};
  std::array<float, kJointCount> inferred{};
  float max_gap_mm = 250.0f;
};

// The weights learned on MSR Action3D's train subjects (s01 s03 s05 s07; leave one
// subject out, `depthcap eval --learn-fusion`), for the matcher's default features.
JointFusion LearnedJointFusion();

Skeleton FuseRootRelative(const Skeleton& retrieved, const Skeleton& live, const JointFusion& fusion,
                          const Intrinsics& k);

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
