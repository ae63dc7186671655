#include "lib/pipeline/user_pipeline.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lib/descriptor/projection.h"
#include "lib/match/features.h"
#include "lib/skeleton/live_skeleton.h"

namespace depthcap {

bool ObservePerson(const DepthFrame& frame, Mask mask, const PersonStats& stats, const MatchingModel* model,
                   const SkeletonOptions& skeleton, PersonObservation* out) {
  const DescriptorParams params = model ? model->database().params : DescriptorParams{};
  Result<Descriptor> d = DescribeMask(mask, params);
  if (!d.ok()) return false;
  out->descriptor = std::move(*d);
  out->stats = ToStoredStats(stats);
  Result<Skeleton> live = model ? LiveSkeleton(frame, mask, model->joint_model(), skeleton, model->joint_inference())
                                : LiveSkeleton(frame, mask, nullptr, skeleton);
  out->has_live = live.ok();
  if (live.ok()) out->live = *live;
  // The projection descriptors, only when the model's features use them; made as
  // enrollment makes the database frames' (lib/enroll).
  if (model && !model->empty() && model->options().features.projection_weight > 0) {
    Result<Descriptor> projection = DescribeProjections(frame, mask, ProjectionParams{}, kProjectionDescriptor);
    if (projection.ok()) out->projection = std::move(projection->values);
  }
  out->mask = std::move(mask);
  return true;
}

UserPipeline::UserPipeline(const PipelineOptions& options, std::shared_ptr<const MatchingModel> model)
    : options_(options), recipe_(options.pose), smoother_(options.pose) {
  SetModel(std::move(model));
}

UserPipeline::~UserPipeline() = default;
UserPipeline::UserPipeline(UserPipeline&&) noexcept = default;
UserPipeline& UserPipeline::operator=(UserPipeline&&) noexcept = default;

void UserPipeline::SetModel(std::shared_ptr<const MatchingModel> model) {
  const bool had_joint_model = model_ && model_->joint_model() != nullptr;
  matcher_.reset();  // it points into the old model: gone before the model may go
  window_frames_ = 0;
  model_ = std::move(model);
  if (model_ && !model_->empty()) {
    matcher_ = std::make_unique<StreamingMatcher>(&model_->features(), &model_->index(), options_.matcher);
  }
  recipe_ = RecipeFor(options_, model_.get());
  // The other live skeleton's recipe smooths from the next pose.
  if ((model_ && model_->joint_model() != nullptr) != had_joint_model) smoother_ = PoseSmoother(recipe_);
}

PoseRecipe UserPipeline::RecipeFor(const PipelineOptions& options, const MatchingModel* model) {
  PoseRecipe r = model && model->joint_model() != nullptr ? options.joint_model_pose : options.pose;
  if (model && model->live_bias_frames() > 0) r.fusion.live_bias = DatabaseLiveBias(model->live_bias());
  return r;
}

void UserPipeline::Match(const DepthFrame& frame, const PersonObservation& seen, PipelineOutput* out) {
  if (!matcher_) return;
  FeatureSpec spec = model_->options().features;
  const double db_fy = spec.fy;
  spec.fy = frame.intrinsics.fy > 0 ? frame.intrinsics.fy : spec.fy;
  const std::vector<uint16_t> v =
      FrameFeatures({&seen.descriptor.values, seen.stats, seen.has_live ? &seen.live : nullptr,
                     seen.projection.empty() ? nullptr : &seen.projection},
                    spec);
  const MatchResult r = matcher_->Push(v.data());
  window_frames_ = std::min(window_frames_ + 1, std::max<size_t>(1, options_.matcher.window));
  if (!r.matched) return;
  const Motion& motion = model_->motion(r.motion);
  out->matched = true;
  out->skeleton = Pose(frame, seen, db_fy, spec.fy);
  out->has_skeleton = true;
  out->motion_name = motion.name;
  out->action = motion.action;
  out->progress = static_cast<float>(r.frame) / static_cast<float>(motion.frames.size());
  out->match_cost =
      static_cast<float>(std::sqrt(static_cast<double>(r.cost) / static_cast<double>(window_frames_)) / 32768.0);
  out->match_confidence = r.confidence;
}

// The user is there but was not seen in this frame: what was known of them last.
void UserPipeline::Hold(const PipelineOutput& last, PipelineOutput* out) {
  out->skeleton = last.skeleton;
  out->has_skeleton = true;
  out->held = true;
  out->matched = last.matched;
  out->motion_name = last.motion_name;
  out->action = last.action;
  out->progress = last.progress;
  out->match_cost = last.match_cost;
  out->match_confidence = last.match_confidence;
}

void UserPipeline::Reset() {
  if (matcher_) matcher_->Reset();
  smoother_.Reset();
  window_frames_ = 0;
  has_last_ = false;
}

// The matched frames' skeletons (the best motions', the nearest frames') placed onto
// the live person, refined with the live skeleton, smoothed.
Skeleton UserPipeline::Pose(const DepthFrame& frame, const PersonObservation& seen, double db_fy, double live_fy) {
  const PersonAnchor live = AnchorOf(seen.stats, live_fy);
  auto placed = [&](uint32_t motion, uint32_t index) {
    const MotionFrame& m = model_->frame(motion, index);
    return Retarget(m.skeleton, AnchorOf(m.stats, db_fy), live, frame.intrinsics, options_.retarget);
  };
  std::vector<Skeleton> top, near;
  for (const MatchResult& c : matcher_->ranked()) {
    if (top.size() >= std::max<size_t>(1, recipe_.top_motions)) break;
    top.push_back(placed(c.motion, c.frame));
  }
  const FeatureDatabase& f = model_->features();
  const FrameHits& hits = matcher_->newest_hits();
  std::vector<uint64_t> near_distances;  // the same frames' feature distances, for the weights
  for (size_t i = 0; i < hits.nearest_frames.size() && near.size() < recipe_.nearest_frames; ++i) {
    const uint32_t at = hits.nearest_frames[i], motion = f.motion_of[at];
    near.push_back(placed(motion, static_cast<uint32_t>(at - f.motions[motion].first)));
    if (i < hits.nearest_distances.size()) near_distances.push_back(hits.nearest_distances[i]);
  }
  const bool weighted = near_distances.size() == near.size();
  // The person's view only for a recipe that weighs by it (cells of ViewStepFor the width).
  const PersonView view = recipe_.silhouette ? ViewPerson(frame, seen.mask, ViewStepFor(frame.width)) : PersonView{};
  const Skeleton pose = RefinePose(top, near, seen.has_live ? &seen.live : nullptr, recipe_, frame.intrinsics,
                                   weighted ? &near_distances : nullptr, SilhouetteEvidence{&view});
  return smoother_.Push(pose, frame.intrinsics, frame.capture_time_us);
}

void UserPipeline::Update(const DepthFrame& frame, const PersonObservation* seen, PipelineOutput* out) {
  if (seen) {
    Match(frame, *seen, out);
    if (!out->matched && seen->has_live) {
      out->skeleton = seen->live;
      out->has_skeleton = true;
    }
  }
  if (out->has_skeleton) {
    last_ = *out;
    has_last_ = true;
  } else if (out->user_present && has_last_) {
    Hold(last_, out);
  }
}

}  // namespace depthcap
