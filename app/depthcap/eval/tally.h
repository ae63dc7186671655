// The joint error of `depthcap eval`'s poses against the ground truth: mm, root =
// torso (MSR Action3D's spine joint). Absolute MPJPE over the 15 joints;
// root-relative over the 14 others; PCK@100 mm and the paper's p (a frame is right
// when its root-relative mean joint error is <= 150 mm) root-relative too.
#pragma once
#include <array>
#include <vector>

#include "lib/core/skeleton.h"

namespace depthcap::app {

struct PoseTally {
  double abs_sum = 0, root_sum = 0;
  long frames = 0, right = 0, joints = 0, pck = 0;
  long unscored = 0;  // frames whose truth lacks joints (HasEveryJoint): not scored
  std::array<double, kJointCount> joint_sum{};
  std::array<long, kJointCount> joint_count{};
  std::vector<float> frame_errors;  // root-relative, mm

  // Scores `out` against `truth`; a truth without every joint (the tracker lost the
  // person) is no pose to score against: counted in unscored only.
  void Add(const Skeleton& out, const Skeleton& truth);
  void Merge(const PoseTally& other);  // as if other's frames were added here
  double mpjpe_abs() const { return frames ? abs_sum / static_cast<double>(frames) : 0; }
  double mpjpe_root() const { return frames ? root_sum / static_cast<double>(frames) : 0; }
  double p() const { return frames ? 100.0 * static_cast<double>(right) / static_cast<double>(frames) : 0; }
  double pck100() const { return joints ? 100.0 * static_cast<double>(pck) / static_cast<double>(joints) : 0; }
};

}  // namespace depthcap::app
