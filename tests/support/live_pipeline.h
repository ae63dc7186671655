// LivePipeline, a test oracle: one depth frame in, the person in it out: their 15
// joints (mm), the recognised motion, and whether a user entered or left. The
// single-person pipeline the daemon ran before it followed several people; with one
// person in view MultiPipeline (lib/pipeline/multi_pipeline.h) must give its outputs
// bit for bit, and the per-user stages are tested through it.
//
// Per frame: SegmentPerson, then the person's UserPipeline (user_pipeline.h):
// DescribeMask (with the model's DescriptorParams) -> the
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

#include <memory>

#include "lib/core/depth_frame.h"
#include "lib/pipeline/matching_model.h"
#include "lib/pipeline/presence.h"
#include "lib/pipeline/user_pipeline.h"

namespace depthcap {

class LivePipeline {
 public:
  LivePipeline(const PipelineOptions& options, std::shared_ptr<const MatchingModel> model);
  ~LivePipeline();

  void SetModel(std::shared_ptr<const MatchingModel> model);
  const std::shared_ptr<const MatchingModel>& model() const { return model_; }

  PipelineOutput Process(const DepthFrame& frame);

 private:
  void ApplyPendingModel();

  PipelineOptions options_;
  std::shared_ptr<const MatchingModel> model_, pending_;
  bool has_pending_ = false;
  PresenceFilter presence_;
  UserPipeline user_;
};

}  // namespace depthcap
