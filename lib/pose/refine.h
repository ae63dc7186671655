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
#include <optional>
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

// Weights for candidates found at feature-space `squared_distances` (any order):
// ((d_min + 1) / (d_i + 1))^power, scaled so that their mean is 1 (together they weigh
// as much as unweighted). power 0 or an empty input: all 1.
std::vector<float> NearnessWeights(const std::vector<uint64_t>& squared_distances, float power);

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

// The live skeleton's systematic offset from the skeletons it is fused with, as
// JointFusion::live_bias holds it: per joint, over the pairs added, the offsets
//   (live_j - live_torso) - (reference_j - reference_torso)   (mm, camera axes),
// from the pairs where the live joint and the reference's joint and torso have a
// confidence > 0 and finite positions (the torso's own entry stays 0). A joint model whose training
// skeletons define the joints otherwise than the database's skeletons do (the
// synthetic performer's anatomical joints against MSR Action3D's tracker's: the
// head and neck about 180 mm apart, mostly in depth) is offset so in every frame; a
// database whose
// skeletons are the live skeletons themselves gives 0.
class LiveOffsets {
 public:
  LiveOffsets();
  // One person in one frame: their live skeleton and the reference skeleton (a
  // database frame's stored skeleton, a ground truth).
  void Add(const Skeleton& live, const Skeleton& reference);
  // The mean offset per joint and axis; 0 for a joint no pair had.
  std::array<Point3, kJointCount> Mean() const;
  // The median offset per joint and axis, to the millimetre (offsets beyond
  // +-kMedianRangeMm count at that bound): what the frames share, not the few a
  // wrong live joint throws far; 0 for a joint no pair had.
  std::array<Point3, kJointCount> Median() const;
  // The pairs that gave at least one joint.
  size_t pairs() const { return pairs_; }

  static constexpr int kMedianRangeMm = 2000;

 private:
  static constexpr size_t kBins = 2 * kMedianRangeMm + 1;
  // The offset of rank `rank` (1-based) of joint j's axis, to the millimetre.
  float Quantile(size_t j, size_t axis, size_t rank) const;
  std::array<std::array<double, 3>, kJointCount> sum_{};
  std::array<size_t, kJointCount> count_{};
  std::vector<uint32_t> histogram_;  // [joint][axis][bin], 1 mm bins from -kMedianRangeMm
  size_t pairs_ = 0;
};

// Whether live offsets (LiveOffsets::Median) say the live skeleton defines its joints
// otherwise than the reference does: some joint of the trunk (the head, neck,
// shoulders, hips: rigid about the torso, so their offset is a definition, not a
// pose's mistake) more than kOtherDefinitionMm off. Measured on MSR Action3D's
// databases (docs/accuracy.md, "The live bias comes from the database"): a joint
// model trained on such skeletons 11 mm at most, the morphological skeleton 52-125
// mm, a model of the synthetic performer 128-194 mm.
inline constexpr float kOtherDefinitionMm = 50.0f;
bool DefinesJointsOtherwise(const std::array<Point3, kJointCount>& offsets);

// The live bias a database's median offsets give the fusion: the offsets where they
// define the joints otherwise (DefinesJointsOtherwise), else none (all 0: the live
// skeleton defines its joints as the database does, and what offsets remain are its
// pose-dependent mistakes, which the fusion's weights and gap already answer).
std::array<Point3, kJointCount> DatabaseLiveBias(const std::array<Point3, kJointCount>& median_offsets);

// The candidates' weighting by their agreement with the live silhouette and depth
// (silhouette.h): SilhouetteWeights(fits, tau_mm) of the whole candidate, the fits
// computed with `params`.
struct SilhouetteWeighting {
  float tau_mm = 25.0f;
  SilhouetteParams params{};
};

// How RefinePose makes one frame's pose, and how the caller smooths the stream
// (PoseSmoother(recipe)).
struct PoseRecipe {
  size_t top_motions = 1;                         // of `top`, the best motions' aligned frames
  size_t nearest_frames = 0;                      // of `nearest`, the nearest database frames
  float nearness_power = 0;                       // NearnessWeights' power for the nearest frames (0: equal weights)
  std::optional<SilhouetteWeighting> silhouette;  // none: the silhouette is not used
  bool fuse = false;                              // fuse with the live skeleton by `fusion`
  JointFusion fusion;
  float smooth_alpha = 1.0f;          // PoseSmoother's alpha; 1: no smoothing
  float smooth_reference_hz = 15.0f;  // smooth_alpha is per frame at this rate (MSR Action3D's)
};

// The live person for the silhouette weights: their view, from which the candidates'
// fits are computed, or those fits already computed (one per `top` and one per
// `nearest` candidate, in their orders; used when both are given and long enough).
struct SilhouetteEvidence {
  const PersonView* view = nullptr;
  const std::vector<SilhouetteFit>* top_fits = nullptr;
  const std::vector<SilhouetteFit>* nearest_fits = nullptr;
};

// The candidates a pose is averaged from, with a weight per candidate and joint.
struct PoseCandidates {
  std::vector<Skeleton> skeletons;
  std::vector<JointWeights> weights;  // one per skeleton

  // Multiplies every weight by w's (one per skeleton and joint; REQUIRES: as many).
  void Weigh(const std::vector<JointWeights>& w);
};

// The first recipe.top_motions of `top` (the best motions' aligned frames, by cost;
// weight 1 each) and the first recipe.nearest_frames of `nearest` (the nearest
// database frames, nearest first), fewer where they hold fewer, all retargeted onto
// the live person. With nearest_distances (the feature-space squared distances of
// `nearest`, in its order, at least as many as are taken) the nearest frames weigh
// NearnessWeights(distances, recipe.nearness_power). With recipe.silhouette and
// fits for every candidate (SilhouetteEvidence), every weight is multiplied by the
// candidate's SilhouetteWeights: candidates the silhouette and depth contradict
// weigh less.
PoseCandidates PoolCandidates(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest,
                              const PoseRecipe& recipe, const Intrinsics& k,
                              const std::vector<uint64_t>* nearest_distances = nullptr,
                              const SilhouetteEvidence& silhouette = {});

// The silhouette fits of the first n of `top` and the first m of `nearest` (as
// PoolCandidates takes them): the evidence's own when it has enough, else computed
// from its view with `params`; empty when it has neither.
std::vector<SilhouetteFit> CandidateFits(const SilhouetteEvidence& evidence, const std::vector<Skeleton>& top, size_t n,
                                         const std::vector<Skeleton>& nearest, size_t m, const SilhouetteParams& params,
                                         const Intrinsics& k);

// The weighted mean of the candidates (AverageSkeletonsPerJoint); a single candidate
// is itself, none a default Skeleton.
Skeleton AverageCandidates(const PoseCandidates& candidates, const Intrinsics& k);

// One frame's pose from what the matcher found (all retargeted onto the live
// person): AverageCandidates(PoolCandidates(...)), then, with recipe.fuse and a live
// morphological skeleton (`live`; null: none), FuseRootRelative with recipe.fusion.
// Smoothing is the caller's, with a PoseSmoother(recipe) per person.
Skeleton RefinePose(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest, const Skeleton* live,
                    const PoseRecipe& recipe, const Intrinsics& k,
                    const std::vector<uint64_t>* nearest_distances = nullptr,
                    const SilhouetteEvidence& silhouette = {});

// The recipe chosen on MSR Action3D's train subjects (s01 s03 s05 s07, leaving one
// subject out; `depthcap eval` prints it and docs/accuracy.md explains each choice)
// for the matcher's features (MatchingFeatureSpec(), features.h): the daemon's
// default. Pass RefinePose the matcher's FrameHits::nearest_distances and the live
// person's view.
PoseRecipe LearnedPoseRecipe();

// The same choice with the learned joint estimator as the live skeleton (a database
// with a joint model; `depthcap eval --joint-model ... --cross-fit-models ...`,
// docs/accuracy.md "The learned live skeleton"): the daemon's recipe for such a
// database.
PoseRecipe JointModelPoseRecipe();

// Exponential smoothing of a skeleton stream: out = a * new + (1 - a) * previous
// out, per joint with the joint's alpha (the first frame, and the first after Reset,
// pass unchanged). Alphas are clamped to (0, 1]; when every alpha is >= 1 frames pass
// unchanged and nothing is kept. Alpha is per frame at the rate it was chosen at.
// Pushed with capture times and a reference rate (frames per second), a frame that
// comes n reference intervals after the previous one is blended with 1 - (1 - a)^n,
// so the smoothing lasts as long in seconds at any camera rate (n clamped to
// 0.1..10; a time that does not advance counts as one interval).
class PoseSmoother {
 public:
  // The recipe's smoothing: smooth_alpha for every joint, at smooth_reference_hz.
  explicit PoseSmoother(const PoseRecipe& recipe);
  // `alpha` per joint (skeleton.h's order), at `reference_hz` (0: every push is one
  // interval).
  PoseSmoother(const std::array<float, kJointCount>& alpha, float reference_hz);
  Skeleton Push(const Skeleton& s, const Intrinsics& k) { return Blend(s, k, 1.0f); }
  Skeleton Push(const Skeleton& s, const Intrinsics& k, int64_t capture_time_us);
  void Reset() { has_ = false; }

 private:
  Skeleton Blend(const Skeleton& s, const Intrinsics& k, float intervals);

  std::array<float, kJointCount> alpha_{};
  float reference_hz_ = 0;
  bool smooths_ = false;  // some alpha < 1
  bool has_ = false;
  int64_t last_time_us_ = 0;
  Skeleton last_;
};

}  // namespace depthcap
