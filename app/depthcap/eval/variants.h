// The pose variants of `depthcap eval`'s ablation, each the output skeleton of every
// streamed frame (setup.h), scored against the ground truth (tally.h). A variant is
// the daemon's PoseRecipe (lib/pose/refine.h), run by RefinePose and PoseSmoother
// exactly as the daemon runs it, or such a recipe plus steps tried and not taken
// (untaken.h), which only the eval runs.
//
// Errors in mm; root = torso. Thread-safety: pure functions.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/depthcap/eval/setup.h"
#include "app/depthcap/eval/tally.h"
#include "app/depthcap/eval/untaken.h"
#include "lib/pose/refine.h"

namespace depthcap::app {

struct PoseVariant {
  std::string name;
  size_t top_k = 1;                      // PoseRecipe::top_motions
  size_t near_k = 0;                     // PoseRecipe::nearest_frames
  bool fuse = false;                     // PoseRecipe::fuse (the weights: ScoreVariant's fusion)
  float smooth = 1.0f;                   // PoseRecipe::smooth_alpha, 1 = none
  float nearness = 0;                    // PoseRecipe::nearness_power, 0 = equal weights
  std::optional<float> silhouette{};     // PoseRecipe::silhouette's tau_mm; none: the silhouette unused
  SilhouetteParams silhouette_params{};  // PoseRecipe::silhouette's params (the fits' own)
  size_t vote_window = 0;                // > 0: pools only from the action most of the last this
                                         // many frames' best motions vote for (PoolWithinAction)
  // Not taken (untaken.h; docs/accuracy.md):
  float keep = 1.0f;                  // RobustAverageSkeletons' keep_share of the pool, 1 = the plain mean
  std::optional<float> widen{};       // PoseSpread (mm) above which the pool is the top-8 motions and 32 nearest frames
  std::optional<float> smooth_ext{};  // PoseSmoother alpha for hands and feet (else smooth)
  std::optional<PoseCalibration> calibration{};  // applied to the average, before the fusion
  bool per_part = false;                         // silhouette weights per body part (PartSilhouetteWeights)
  bool differential = false;                     // fuse with DifferentialLive instead of the live skeleton

  // True when the variant is a PoseRecipe alone (no step of the untaken ones).
  bool IsRecipe() const;
};

// The variant's PoseRecipe part (the untaken steps left out), and a recipe as a
// variant (its fusion weights stay the recipe's: pass them to ScoreVariant).
PoseRecipe RecipeOf(const PoseVariant& v, const JointFusion& fusion);
PoseVariant VariantOf(const PoseRecipe& r, const std::string& name);

// The streams a variant is scored and learned on: `all`, or with a vote window, their
// pools cut to the voted action (kept in *pooled).
const std::vector<StreamedSequence>& StreamsOf(const std::vector<StreamedSequence>& all, const PoseVariant& v,
                                               std::vector<StreamedSequence>* pooled);

// The variant's average of the frame's candidates, before any fusion or smoothing.
Skeleton UnfusedPose(const StreamedFrame& f, const PoseVariant& v);
// The live skeleton the variant fuses `unfused` (its UnfusedPose) with: the frame's
// morphological skeleton, or with `differential` its DifferentialLive.
Skeleton FusionLive(const StreamedFrame& f, const PoseVariant& v, const Skeleton& unfused);
// The variant's output skeleton for one frame, unsmoothed (with its fusion weights).
Skeleton VariantPose(const StreamedFrame& f, const PoseVariant& v, const JointFusion& fusion);

// The variant's output skeleton for every streamed frame, smoothed per sequence
// (PoseSmoother(RecipeOf(v)), or the hands and feet with smooth_ext), scored.
PoseTally ScoreVariant(const std::vector<StreamedSequence>& streams, const PoseVariant& v, const JointFusion& fusion);

// The per-joint least-squares PoseCalibration of the variant's unfused average (scale
// and offset of each root-relative joint onto the truth's; v's own calibration not
// applied) on `streams`.
PoseCalibration LearnCalibration(const std::vector<StreamedSequence>& streams, const PoseVariant& v);

}  // namespace depthcap::app
