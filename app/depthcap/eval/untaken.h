// The pose steps `depthcap eval` tried and did not take (docs/accuracy.md, "The p
// floor" and "Weighing the candidates by the live silhouette"): rows of its ablation,
// never part of the daemon's PoseRecipe (lib/pose/refine.h). Skeletons in mm in the
// live camera frame; root = torso.
//
// Thread-safety: pure functions.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"
#include "lib/pose/silhouette.h"

namespace depthcap::app {

// A robust root-relative mean of `skeletons` (equal weights), per joint: the torso is
// the mean of the torsos; every other joint is that torso plus the mean offset (mm,
// the joint minus its own skeleton's torso) of the ceil(keep_share * n) candidates
// whose offsets lie nearest (Euclidean) to the per-coordinate median offset. So one
// candidate's stray limb (an arm raised where the others hang) no longer drags the
// joint. keep_share 1: the plain mean (AverageSkeletons with equal weights); near 0:
// the candidate nearest the median alone. Confidences: the plain mean; pixels
// re-projected with k. keep_share is clamped to (0, 1]; empty input: a default Skeleton.
Skeleton RobustAverageSkeletons(const std::vector<Skeleton>& skeletons, float keep_share, const Intrinsics& k);

// How much `skeletons` disagree, mm: the mean over the skeletons and the non-torso
// joints of the distance between a skeleton's root-relative joint (joint minus its
// torso) and the mean root-relative joint of all of them. 0 for fewer than two.
float PoseSpread(const std::vector<Skeleton>& skeletons);

// The live observation as a correction of the candidates rather than as a skeleton:
// the candidates' own live morphological skeletons (stored at enrollment, retargeted
// like them) averaged into `candidates_live`, and the live skeleton's difference from
// that average added to `average` (the candidates' averaged output skeleton):
//   torso:   average_torso + (live_torso - candidates_live_torso)
//   joint j: that torso + (average_j - average_torso)
//            + ((live_j - live_torso) - (candidates_live_j - candidates_live_torso))
// The morphological skeleton's systematic errors (a hand found at the fingertips,
// shoulders inset in the silhouette), which depend on the pose, cancel in the
// difference. Confidences: the live one's, 0 where either live skeleton lacks the
// joint. Pass the result to FuseRootRelative (refine.h) as its `live` (live_bias zero).
Skeleton DifferentialLive(const Skeleton& average, const Skeleton& live, const Skeleton& candidates_live,
                          const Intrinsics& k);

// A learned linear correction of an averaged pose, per joint, root-relative:
//   rel'_j = scale_j * rel_j + offset_j   (rel_j = joint minus torso, mm)
// with the torso kept. Averaging candidates draws the extremities towards the body
// and retargeting by height misjudges limb lengths; both are systematic, so a
// per-joint least-squares fit on training frames removes part of them.
struct PoseCalibration {
  std::array<float, kJointCount> scale = Ones();
  std::array<Point3, kJointCount> offset{};  // mm, camera axes

  static constexpr std::array<float, kJointCount> Ones() {
    std::array<float, kJointCount> a{};
    for (float& x : a) x = 1.0f;
    return a;
  }
};
Skeleton CalibrateRootRelative(const Skeleton& s, const PoseCalibration& c, const Intrinsics& k);

// The silhouette weights per body part: each part of the pose follows the candidates
// whose that part agrees with the live silhouette, rather than every joint the
// candidates that agree as a whole (SilhouetteWeights, silhouette.h).
enum class BodyPart : int { kTrunk = 0, kLeftArm, kRightArm, kLeftLeg, kRightLeg };
inline constexpr size_t kBodyPartCount = 5;
// Head, neck, torso, shoulders and hips: the trunk; elbows and hands: the arms; knees
// and feet: the legs.
BodyPart PartOf(Joint j);

// A candidate's silhouette cost per part, mm: the mean SilhouettePointCost of the
// part's SilhouettePoints (a joint's point belongs to the joint's part, a bone's
// samples to the part of its outer joint: a shoulder-to-elbow bone to the arm; 0 for
// a part without points) plus fit.cover, the whole person's term (fit: a
// FitSilhouette with this view and params). All 0 for an empty view or k.fx <= 0.
using PartCosts = std::array<float, kBodyPartCount>;
PartCosts PartSilhouetteCosts(const Skeleton& s, const SilhouetteFit& fit, const PersonView& view, const Intrinsics& k,
                              const SilhouetteParams& params);

// Per candidate of `costs` and per joint: exp(-(cost - lowest cost) / tau_mm), the
// cost being the candidate's cost of the joint's part, so in each part the
// best-agreeing candidate weighs 1. tau_mm <= 0: all 1.
std::vector<JointWeights> PartSilhouetteWeights(const std::vector<PartCosts>& costs, float tau_mm);

}  // namespace depthcap::app
