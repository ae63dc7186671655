#include "tests/support/live_pipeline.h"

#include <utility>

#include "lib/segment/segment.h"

namespace depthcap {

LivePipeline::LivePipeline(const PipelineOptions& options, std::shared_ptr<const MatchingModel> model)
    : options_(options), presence_(options.enter_frames, options.leave_frames), user_(options, nullptr) {
  pending_ = std::move(model);
  has_pending_ = true;
  ApplyPendingModel();
}

LivePipeline::~LivePipeline() = default;

void LivePipeline::SetModel(std::shared_ptr<const MatchingModel> model) {
  pending_ = std::move(model);
  has_pending_ = true;
}

void LivePipeline::ApplyPendingModel() {
  if (!has_pending_) return;
  model_ = std::move(pending_);  // the old one lives on in user_ until its matcher is gone
  pending_.reset();
  has_pending_ = false;
  user_.SetModel(model_);
}

PipelineOutput LivePipeline::Process(const DepthFrame& frame) {
  ApplyPendingModel();
  PipelineOutput out;
  out.frame_number = frame.frame_number;
  out.capture_time_us = frame.capture_time_us;
  PersonObservation seen;
  Result<Segmentation> person = SegmentPerson(frame, options_.segment);
  out.person_seen = person.ok() && ObservePerson(frame, std::move(person->mask), person->stats, model_.get(),
                                                 options_.skeleton, &seen);
  out.change = presence_.Update(out.person_seen);
  out.user_present = presence_.present();
  if (out.change == PresenceChange::kLeft) user_.Reset();
  user_.Update(frame, out.person_seen ? &seen : nullptr, &out);
  return out;
}

}  // namespace depthcap
