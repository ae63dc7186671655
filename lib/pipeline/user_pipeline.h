// UserPipeline: the part of the live pipeline that follows one person, given that
// person's mask and PersonStats in each frame (segmentation is the caller's:
// MultiPipeline finds the people; tests/support/live_pipeline.h, the single-person
// oracle the tests compare it with, calls SegmentPerson).
//
// ObservePerson describes the person: DescribeMask (the model's DescriptorParams),
// the live skeleton (forest::EstimateSkeleton with the model's joint model when it
// has one, else MorphologicalSkeleton) and, when the model's FeatureSpec has
// projection_weight > 0, DescribeProjections (ProjectionParams{},
// kProjectionDescriptor). A person is "seen" when the descriptor succeeds.
//
// UserPipeline::Update then runs the per-user state:
// FrameFeatures -> StreamingMatcher (this user's window) -> Retarget + RefinePose ->
// PoseSmoother (this user's); the skeleton and match of the last frame with one are
// held while the user is present but unseen.
//
// Model swap: SetModel() takes effect at once; the matcher's window is reset (a
// window of another database's features means nothing) and, when the live skeleton's
// recipe changes with it, the smoothing starts again; the held output stays.
// Deterministic: the same observations and model give the same outputs, bit for bit.
// Thread-safety: one thread per UserPipeline (the model may be shared).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/descriptor/descriptor.h"
#include "lib/match/matcher.h"
#include "lib/pipeline/matching_model.h"
#include "lib/pipeline/presence.h"
#include "lib/pose/refine.h"
#include "lib/pose/retarget.h"
#include "lib/segment/background.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "lib/store/motion.h"

namespace depthcap {

struct PipelineOptions {
  BackgroundTuning background;  // MultiPipeline's learned empty room (off by default)
  SegmenterOptions segment;
  SkeletonOptions skeleton;
  MatcherParams matcher;  // window, shortlist, max_cost_per_frame
  RetargetParams retarget;
  PoseRecipe pose = LearnedPoseRecipe();                 // with the morphological live skeleton
  PoseRecipe joint_model_pose = JointModelPoseRecipe();  // with a database's joint model
  int enter_frames = 2;                                  // presence hysteresis, frames
  int leave_frames = 5;
  // MultiPipeline's tracker: frames before a user who vanished mid-view is lost
  // (TrackerOptions::vanished_leave_frames, kept within leave_frames..30)
  int vanished_leave_frames = 15;
};

struct PipelineOutput {
  uint64_t frame_number = 0;                      // the frame's, as the source numbered it
  int64_t capture_time_us = 0;                    // the frame's capture time, us
  bool person_seen = false;                       // segmented with an outline in this frame
  bool user_present = false;                      // after the hysteresis: a user to report
  PresenceChange change = PresenceChange::kNone;  // entered / left with this frame
  bool has_skeleton = false;                      // `skeleton` is valid (always when user_present)
  bool held = false;                              // skeleton and match repeated from an earlier frame
  Skeleton skeleton;                              // mm, camera frame, with confidences
  bool matched = false;
  std::string motion_name, action;  // of the matched motion
  float progress = 0;               // aligned frame / motion length, in [0, 1)
  float match_cost = 0;             // RMS feature distance per window frame, UQ1.15 units / 32768
  float match_confidence = 0;       // 0..1 (matcher.h)
};

// One person in one frame, described for matching.
struct PersonObservation {
  StoredPersonStats stats;
  Descriptor descriptor;
  bool has_live = false;
  Skeleton live;
  // Side then top projection descriptors; empty when not asked for (the model's
  // projection_weight is 0) or when the person gives no usable projection.
  std::vector<uint16_t> projection;
  // The person's mask, for the pose's silhouette weights (lib/pose/silhouette.h).
  Mask mask;
};

// Describes the person `mask` / `stats` of `frame` with `model` (null: the default
// DescriptorParams and the morphological skeleton). False (the person is not seen)
// when the descriptor fails; *out is then unspecified.
bool ObservePerson(const DepthFrame& frame, Mask mask, const PersonStats& stats, const MatchingModel* model,
                   const SkeletonOptions& skeleton, PersonObservation* out);

class UserPipeline {
 public:
  UserPipeline(const PipelineOptions& options, std::shared_ptr<const MatchingModel> model);
  ~UserPipeline();
  UserPipeline(UserPipeline&&) noexcept;
  UserPipeline& operator=(UserPipeline&&) noexcept;

  void SetModel(std::shared_ptr<const MatchingModel> model);
  const std::shared_ptr<const MatchingModel>& model() const { return model_; }

  // One frame of this user. `seen`: the person's observation (ObservePerson with
  // this model), null when not seen. Reads out->user_present (set by the caller's
  // hysteresis); fills out's skeleton and match fields (person_seen, change and the
  // frame's number and time are the caller's).
  void Update(const DepthFrame& frame, const PersonObservation* seen, PipelineOutput* out);

  // The user left: the matcher's window, the smoothing and the held output go.
  void Reset();

  // The pose recipe for the model's live skeleton (PipelineOptions), its live bias
  // the database's (DatabaseLiveBias(MatchingModel::live_bias), lib/pose/refine.h:
  // the median offsets where the database defines the joints otherwise, else none).
  // The recipe's own bias stays only for a database without live skeletons (files
  // enrolled before schema 3). Null model: options.pose.
  static PoseRecipe RecipeFor(const PipelineOptions& options, const MatchingModel* model);

 private:
  void Match(const DepthFrame& frame, const PersonObservation& seen, PipelineOutput* out);
  Skeleton Pose(const DepthFrame& frame, const PersonObservation& seen, double db_fy, double live_fy);
  static void Hold(const PipelineOutput& last, PipelineOutput* out);

  PipelineOptions options_;
  std::shared_ptr<const MatchingModel> model_;
  std::unique_ptr<StreamingMatcher> matcher_;
  size_t window_frames_ = 0;  // live frames in the matcher's window
  PoseRecipe recipe_;         // RecipeFor(options_, model_), set with the model
  PoseSmoother smoother_;
  bool has_last_ = false;
  PipelineOutput last_;  // the last frame with a skeleton
};

}  // namespace depthcap
