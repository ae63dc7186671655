// Pose beyond retrieval: the skeletons of several matched database frames averaged,
// refined per joint against the live morphological skeleton, and smoothed in time.
//
// All skeletons are in mm in the live camera frame (already retargeted onto the live
// person, retarget.h). "Root-relative" means relative to the torso joint.
//
// Thread-safety: pure functions; a PoseSmoother belongs to one thread.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"
#include "lib/pose/silhouette.h"

namespace depthcap {

// The weighted mean of the joints of `skeletons` (weights >= 0, one per skeleton;
// all zero or empty inputs: a default Skeleton). Confidences are averaged the same
// way; pixels re-projected with k.
// REQUIRES: weights.size() == skeletons.size().
Skeleton AverageSkeletons(const std::vector<Skeleton>& skeletons, const std::vector<float>& weights,
                          const Intrinsics& k);

// The same with a weight per skeleton and joint (weights[s][j] >= 0).
// REQUIRES: weights.size() == skeletons.size().
Skeleton AverageSkeletonsPerJoint(const std::vector<Skeleton>& skeletons, const std::vector<JointWeights>& weights,
                                  const Intrinsics& k);

// A robust root-relative mean of `skeletons` (equal weights), per joint: the torso is
// the mean of the torsos; every other joint is that torso plus the mean offset (mm,
// the joint minus its own skeleton's torso) of the ceil(keep_share * n) candidates
// whose offsets lie nearest (Euclidean) to the per-coordinate median offset. So one
// candidate's stray limb (an arm raised where the others hang) no longer drags the
// joint. keep_share 1: the plain mean (AverageSkeletons with equal weights); near 0:
// the candidate nearest the median alone. Confidences: the plain mean; pixels
// re-projected with k. keep_share is clamped to (0, 1]; empty input: a default Skeleton.
Skeleton RobustAverageSkeletons(const std::vector<Skeleton>& skeletons, float keep_share, const Intrinsics& k);

// Weights for candidates found at feature-space `squared_distances` (any order):
// ((d_min + 1) / (d_i + 1))^power, scaled so that their mean is 1 (together they weigh
// as much as unweighted). power 0 or an empty input: all 1.
std::vector<float> NearnessWeights(const std::vector<uint64_t>& squared_distances, float power);

// How much `skeletons` disagree, mm: the mean over the skeletons and the non-torso
// joints of the distance between a skeleton's root-relative joint (joint minus its
// torso) and the mean root-relative joint of all of them. 0 for fewer than two.
float PoseSpread(const std::vector<Skeleton>& skeletons);

// How far to trust a live joint over the retrieved one along each camera axis, each
// in [0, 1]: the live skeleton reads x and y from the image and z from the surface
// depth, and the retrieved pose errs differently along each.
struct AxisWeights {
  float x = 0, y = 0, z = 0;
  static constexpr AxisWeights All(float w) { return {w, w, w}; }
};

// Per joint, how far to trust the live skeleton over the retrieved one, per axis:
// `measured` for live joints of confidence >= 1, `inferred` for 0 < confidence < 1
// (live joints of confidence 0 are never used). Root-relative: the output joint is
//   out_torso + (r_j - r_torso) + w_j * ((l_j - l_torso - b_j) - (r_j - r_torso)),
// w_j multiplying each axis by its own weight,
// b_j = live_bias[j] (mm), the live skeleton's systematic offset from the true joint
// (a hand found at the fingertips, shoulders inset in the silhouette),
// out_torso = r_torso + w_torso (l_torso - r_torso), with w_j = 0 where the live
// root-relative joint is more than max_gap_mm from the retrieved one (a wrong live
// joint: a limb lost or swapped).
struct JointFusion {
  std::array<AxisWeights, kJointCount> measured{};
  std::array<AxisWeights, kJointCount> inferred{};
  std::array<Point3, kJointCount> live_bias{};  // mm, root-relative, camera axes
  float max_gap_mm = 250.0f;
};

Skeleton FuseRootRelative(const Skeleton& retrieved, const Skeleton& live, const JointFusion& fusion,
                          const Intrinsics& k);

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
// joint. Pass the result to FuseRootRelative as its `live` (live_bias zero).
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

// One frame's pose from what the matcher found (all retargeted onto the live person):
// the mean of the first top_motions skeletons of `top` (the best motions' aligned
// frames, by cost) and the first nearest_frames of `nearest` (the nearest database
// frames), averaged robustly when keep_share < 1 (RobustAverageSkeletons), then fused
// with `live` (the live morphological skeleton; null: none); `calibration` (when
// calibrate) applied to the average before the fusion.
// With nearest_distances (the feature-space squared distances of `nearest`, in its
// order) and nearness_power > 0, the nearest frames are weighted by NearnessWeights
// in the plain mean (top motions weigh 1 each; the robust average ignores weights).
// An unsure match averages wider: when widen_above_mm > 0 and the PoseSpread of that
// pool exceeds it, the first wide_top_motions of `top` and wide_nearest_frames of
// `nearest` are averaged instead (extremities drawn towards the pose most candidates
// share, where the few best disagree).
// With the live person's silhouette (SilhouetteEvidence) and silhouette_tau_mm > 0,
// every pooled candidate's weight is also multiplied by its SilhouetteWeights
// (silhouette.h; per joint with silhouette_per_part): candidates whose limbs the
// silhouette and depth contradict weigh less (the plain mean only).
// Smoothing (smooth_alpha) is the caller's, with a PoseSmoother per person.
struct PoseRecipe {
  size_t top_motions = 1;
  size_t nearest_frames = 0;
  bool fuse = false;
  JointFusion fusion;
  float smooth_alpha = 1.0f;
  float smooth_reference_hz = 15.0f;  // smooth_alpha is per frame at this rate (MSR Action3D's)
  float keep_share = 1.0f;  // of the candidates averaged per joint; 1: the plain mean
  float widen_above_mm = 0;  // PoseSpread threshold, mm; 0: never widen
  size_t wide_top_motions = 8;
  size_t wide_nearest_frames = 32;
  float extremity_alpha = 0;  // PoseSmoother alpha for hands and feet; 0: smooth_alpha
  bool calibrate = false;
  PoseCalibration calibration{};
  float nearness_power = 0;  // NearnessWeights for the nearest frames; 0: equal weights
  float silhouette_tau_mm = 0;  // SilhouetteWeights' tau; 0: the silhouette is not used
  bool silhouette_per_part = false;
  SilhouetteParams silhouette{};
};

// The live person for the silhouette weights: their view, from which the candidates'
// fits are computed, or those fits already computed (one per `top` and one per
// `nearest` candidate, in their orders; used when both are given and long enough).
struct SilhouetteEvidence {
  const PersonView* view = nullptr;
  const std::vector<SilhouetteFit>* top_fits = nullptr;
  const std::vector<SilhouetteFit>* nearest_fits = nullptr;
};
Skeleton RefinePose(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest, const Skeleton* live,
                    const PoseRecipe& recipe, const Intrinsics& k,
                    const std::vector<uint64_t>* nearest_distances = nullptr,
                    const SilhouetteEvidence& silhouette = {});

// The recipe chosen on MSR Action3D's train subjects (s01 s03 s05 s07, leaving one
// subject out; `depthcap eval` prints it) for the matcher's features
// (MatchingFeatureSpec(), features.h): the daemon's default.
PoseRecipe LearnedPoseRecipe();

// Exponential smoothing of a skeleton stream: out = a * new + (1 - a) * previous
// out, per joint (the first frame, and the first after Reset, pass unchanged).
// alpha = 1: no smoothing. alpha is clamped to (0, 1]. The second constructor smooths
// the hands and feet with their own alpha (<= 0: alpha), the joints whose retrieved
// position flickers most between neighbouring frames.
// Alpha is per frame at the rate it was chosen at. Pushed with capture times and a
// reference rate (SetReferenceRate, frames per second), a frame that comes n
// reference intervals after the previous one is blended with 1 - (1 - a)^n, so the
// smoothing lasts as long in seconds at any camera rate (n clamped to 0.1..10; a time
// that does not advance counts as one interval).
class PoseSmoother {
 public:
  explicit PoseSmoother(float alpha) { alpha_.fill(alpha); }
  PoseSmoother(float alpha, float extremity_alpha);
  void SetReferenceRate(float hz) { reference_hz_ = hz; }
  Skeleton Push(const Skeleton& s, const Intrinsics& k) { return Blend(s, k, 1.0f); }
  Skeleton Push(const Skeleton& s, const Intrinsics& k, int64_t capture_time_us);
  void Reset() { has_ = false; }

 private:
  Skeleton Blend(const Skeleton& s, const Intrinsics& k, float intervals);

  std::array<float, kJointCount> alpha_{};
  float reference_hz_ = 0;
  bool has_ = false;
  int64_t last_time_us_ = 0;
  Skeleton last_;
};

}  // namespace depthcap
