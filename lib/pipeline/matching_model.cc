#include "lib/pipeline/matching_model.h"

#include <cassert>

#include "lib/pose/refine.h"

namespace depthcap {

std::shared_ptr<const MatchingModel> MatchingModel::Build(MotionDatabase database, const ModelOptions& options) {
  std::shared_ptr<MatchingModel> model(new MatchingModel());
  model->database_ = std::move(database);
  model->options_ = options;
  model->features_ = FeaturesOf(model->database_, options.features);
  const FeatureDatabase& f = model->features_;
  model->index_.Build(f.values.data(), f.frame_count(), f.dim, options.index);
  LiveOffsets bias;
  for (const Motion& m : model->database_.motions) {
    for (const MotionFrame& frame : m.frames) {
      if (frame.has_live) bias.Add(frame.live, frame.skeleton);
    }
  }
  model->live_bias_ = bias.Median();
  model->live_bias_frames_ = bias.pairs();
  return model;
}

const Motion& MatchingModel::motion(uint32_t motion) const {
  assert(motion < database_.motions.size());
  return database_.motions[motion];
}

const MotionFrame& MatchingModel::frame(uint32_t motion, uint32_t frame) const {
  const Motion& m = this->motion(motion);
  assert(frame < m.frames.size());
  return m.frames[frame];
}

}  // namespace depthcap
