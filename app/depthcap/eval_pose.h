// Pose scoring for `depthcap eval`: each query sequence streamed through the matcher
// once, the retargeted skeletons of its best-matching motions kept per frame, and
// from those every pose variant of the ablation (top-k average, per-joint fusion
// with the live skeleton, smoothing) scored against the ground truth, plus the
// per-joint fusion weights learned from such streams of the train subjects.
//
// Errors in mm; root = torso. Evaluation only (floats, no fixed point).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "app/depthcap/eval_features.h"
#include "lib/match/feature_database.h"
#include "lib/match/frame_index.h"
#include "lib/match/matcher.h"
#include "lib/pose/refine.h"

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

// A database for matching: features, per-frame data, actions, the index.
struct MatchSetup {
  FeatureDatabase db;
  std::vector<const EvalFrame*> db_frames;  // per database frame
  std::vector<int> db_action;               // per motion
  FrameIndex index;
  FeatureSpec spec;
  bool db_live_skeleton = false;  // database features from the morphological skeleton (else stored)
  bool steady_height = false;     // retarget by each person's median height over the motion (else per frame)
  std::vector<float> db_height;   // per database frame: its motion's median height, mm
  // The nearest frames for the pose from features of their own (pose_spec), when
  // separate_pose; else from the matching features' index above.
  bool separate_pose = false;
  FeatureSpec pose_spec;
  FeatureDatabase pose_db;
  FrameIndex pose_index;
};

// Builds the database of `train` for `spec` (and, when pose_spec is given, the
// separate pose index).
void BuildSetup(const std::vector<const EvalSequence*>& train, const FeatureSpec& spec, bool db_live_skeleton,
                MatchSetup* out, const FeatureSpec* pose_spec = nullptr);

// The feature vector of a live (query) frame.
std::vector<uint16_t> LiveFeatures(const EvalFrame& f, const FeatureSpec& spec);

struct StreamedFrame {
  const EvalFrame* frame = nullptr;
  std::vector<Skeleton> top;   // retargeted skeletons of the best motions, by cost
  std::vector<uint64_t> cost;  // their window costs
  std::vector<Skeleton> near;  // retargeted skeletons of the nearest database frames, nearest first
  std::vector<uint64_t> near_dist;  // their squared feature distances
  std::vector<int> top_action, near_action;  // the action of each of top and near
  std::vector<Skeleton> top_live, near_live;  // their live skeletons of enrollment, retargeted
                                              // the same way (confidences 0: none)
  std::vector<SilhouetteFit> top_fit, near_fit;  // per candidate of top and near (AddSilhouetteFits)
  uint32_t motion = 0;         // the best motion
  int action = 0;              // its action
  size_t index = 0;            // the frame's index in its sequence
};
struct StreamedSequence {
  const EvalSequence* seq = nullptr;
  std::vector<StreamedFrame> frames;  // matched frames only
  int voted_action = 0;               // most frequent action of the per-frame best motion
};

// Streams `test` through a matcher over `setup` (index null: every motion), keeping
// the `keep` best motions' skeletons per frame.
StreamedSequence StreamSequence(const EvalSequence& test, const MatchSetup& setup, bool use_index,
                                const MatcherParams& mp, size_t keep, size_t keep_near);

// Every candidate's SilhouetteFit against its frame's view, once, so the variants
// weighing by the silhouette (with these params) do not compute them again.
void AddSilhouetteFits(std::vector<StreamedSequence>* streams, const SilhouetteParams& params);

struct PoseVariant {
  std::string name;
  size_t top_k = 1;
  size_t near_k = 0;  // + this many nearest frames in the mean
  bool fuse = false;
  float smooth = 1.0f;  // PoseSmoother alpha, 1 = none
  float keep = 1.0f;    // PoseRecipe::keep_share (robust average), 1 = the plain mean
  float widen = 0;      // PoseRecipe::widen_above_mm (wide pool: 8 top motions, 32 nearest), 0 = never
  float smooth_ext = 0;  // PoseRecipe::extremity_alpha, 0 = smooth
  bool calibrate = false;
  PoseCalibration calibration{};
  float nearness = 0;  // PoseRecipe::nearness_power, 0 = equal weights
  bool differential = false;  // fuse with DifferentialLive (refine.h) instead of the live skeleton
  float silhouette = 0;  // PoseRecipe::silhouette_tau_mm, 0 = the silhouette unused
  bool per_part = false;  // PoseRecipe::silhouette_per_part
  SilhouetteParams silhouette_params{};  // PoseRecipe::silhouette (the fits' own)
  size_t vote_window = 0;  // > 0: pools only from the action most of the last this
                           // many frames' best motions vote for (PoolWithinAction)
};

// Causal pools within the voted action: per frame, the action the best motions of
// this frame and the window - 1 before it (in its sequence) vote for most (ties: the
// newest frame's when it is among them, else the lowest action number), and top /
// near cut to the candidates of that action (unchanged when none is of it; top
// unchanged when only near has some).
std::vector<StreamedSequence> PoolWithinAction(const std::vector<StreamedSequence>& streams, size_t window);

// The per-joint least-squares PoseCalibration of the variant's unfused, unsmoothed
// average (scale and offset of each root-relative joint onto the truth's) on `streams`.
PoseCalibration LearnCalibration(const std::vector<StreamedSequence>& streams, const PoseVariant& v);

// The variant as the recipe RefinePose takes, and a recipe as a variant (its fusion
// weights stay the recipe's: pass them to ScoreVariant).
PoseRecipe RecipeOf(const PoseVariant& v, const JointFusion& fusion);
PoseVariant VariantOf(const PoseRecipe& r, const std::string& name);

// The variant's output skeleton for every streamed frame, scored.
PoseTally ScoreVariant(const std::vector<StreamedSequence>& streams, const PoseVariant& v, const JointFusion& fusion);

// Per-joint fusion weights (grid 0, 0.1, .., 1 per joint and confidence class, the
// same on every axis; gap from a short list) minimising the root-relative error of the
// top-k average on `streams` (the train subjects' leave-one-out streams).
// use_bias: also learn (and subtract) the live joints' mean offset from the truth.
// per_axis: then each axis's weight on its own (coordinate descent on the same grid).
// base: the pose variant fused (its fuse and smoothing are ignored).
JointFusion LearnFusion(const std::vector<StreamedSequence>& streams, const PoseVariant& base, bool use_bias,
                        bool per_axis = false);

// The fusion weights of `start` (its gap and bias kept) re-chosen for p: one weight at
// a time (joint and confidence class, grid 0, 0.1, .., 1, the same on every axis; up
// to 4 sweeps), the one giving the most frames of `streams` whose root-relative mean
// error of the fused, unsmoothed pose is <= 150 mm (ties: the lower total error).
// Non-differential fusion.
JointFusion LearnFusionForP(const std::vector<StreamedSequence>& streams, const PoseVariant& base,
                            const JointFusion& start);

// The weights as text: a C++ initializer for LearnedJointFusion() and a table row.
std::string FusionText(const JointFusion& f);

}  // namespace depthcap::app
