// LivePipeline: one depth frame in, the person in it out: their 15 joints (mm), the
// recognised motion, and whether a user entered or left.
//
// Per frame: SegmentPerson -> DescribeMask (with the model's DescriptorParams) -> the
// live skeleton (forest::EstimateSkeleton with the model's joint model when it has
// one, else MorphologicalSkeleton, as the database's frames got theirs) ->
// DescribeProjections (ProjectionParams{},
// kProjectionDescriptor; only when the model's FeatureSpec has projection_weight > 0)
// -> FrameFeatures (the model's FeatureSpec, with the live
// frame's focal length) -> StreamingMatcher (window, shortlist, no-match threshold)
// -> the skeletons of the best motions' aligned frames and of the nearest database
// frames, each Retarget-ed onto the live person, combined and fused with the live
// skeleton by RefinePose (lib/pose/refine.h; PoseRecipe, by default the learned one;
// with the person's silhouette and depth when the recipe weighs candidates by them;
// JointModelPoseRecipe when the model has a joint model)
// and smoothed over time (PoseSmoother, reset when the user leaves). A person is "seen" in a frame when segmentation
// and the descriptor succeed; PresenceFilter turns that into enter/leave events.
//
// Output skeleton: the retargeted, fused match when there is one, else the live
// skeleton; while a present user is missed for a few frames (before
// the leave hysteresis ends) the last skeleton and match are repeated (`held`).
//
// Model swap: SetModel() takes effect at the next Process(); the matcher's window is
// reset (a window of another database's features means nothing), the user stays.
// A null or empty model: joints from the live skeleton only, never a match (a null
// model: the morphological skeleton).
//
// Deterministic: the same frames and model give the same outputs, bit for bit.
// Thread-safety: one thread per LivePipeline (the model may be shared, see
// matching_model.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"
#include "lib/match/matcher.h"
#include "lib/pipeline/matching_model.h"
#include "lib/pipeline/presence.h"
#include "lib/pose/refine.h"
#include "lib/pose/retarget.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"

namespace depthcap {

struct PipelineOptions {
  SegmenterOptions segment;
  SkeletonOptions skeleton;
  MatcherParams matcher;  // window, shortlist, max_cost_per_frame
  RetargetParams retarget;
  PoseRecipe pose = LearnedPoseRecipe();                 // with the morphological live skeleton
  PoseRecipe joint_model_pose = JointModelPoseRecipe();  // with a database's joint model
  int enter_frames = 2;                                  // presence hysteresis, frames
  int leave_frames = 5;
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

class LivePipeline {
 public:
  LivePipeline(const PipelineOptions& options, std::shared_ptr<const MatchingModel> model);
  ~LivePipeline();

  void SetModel(std::shared_ptr<const MatchingModel> model);
  const std::shared_ptr<const MatchingModel>& model() const { return model_; }

  PipelineOutput Process(const DepthFrame& frame);

 private:
  struct Seen;
  bool Observe(const DepthFrame& frame, Seen* seen) const;
  void Match(const DepthFrame& frame, const Seen& seen, PipelineOutput* out);
  Skeleton Pose(const DepthFrame& frame, const Seen& seen, double db_fy, double live_fy);
  void ApplyPendingModel();
  // The pose recipe for the model's live skeleton (PipelineOptions).
  const PoseRecipe& Recipe() const;
  void ResetMatch();
  static void Hold(const PipelineOutput& last, PipelineOutput* out);

  PipelineOptions options_;
  std::shared_ptr<const MatchingModel> model_, pending_;
  bool has_pending_ = false;
  std::unique_ptr<StreamingMatcher> matcher_;
  size_t window_frames_ = 0;  // live frames in the matcher's window
  PresenceFilter presence_;
  PoseSmoother smoother_;
  bool has_last_ = false;
  PipelineOutput last_;  // the last frame with a skeleton
};

}  // namespace depthcap
