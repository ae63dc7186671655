#include "app/depthcapd/pipeline_settings.h"

#include <cmath>

#include "lib/pipeline/feature_names.h"

namespace depthcap::daemon {

PipelineOptions PipelineOptionsFrom(const ServiceSettings& s) {
  PipelineOptions p;
  p.matcher.window = static_cast<size_t>(s.config.window);
  p.matcher.shortlist.max_motions = static_cast<size_t>(s.config.shortlist);
  p.skeleton.right_handed = s.config.right_handed;
  p.background.learn_frames = s.config.learn_room_frames;
  if (s.config.max_cost > 0) {
    const double q = s.config.max_cost * 32768.0;
    p.matcher.max_cost_per_frame = static_cast<uint64_t>(std::llround(q * q));
  }
  return p;
}

Result<ModelOptions> ModelOptionsFrom(const ServiceSettings& s) {
  Result<FeatureSet> set = ParseFeatureSet(s.config.features);
  if (!set.ok()) return set.status();
  ModelOptions m;
  // kBody with the weights chosen for it on MSR Action3D (lib/match/features.h).
  m.features = *set == FeatureSet::kBody ? MatchingFeatureSpec() : FeatureSpec{};
  m.features.set = *set;
  return m;
}

}  // namespace depthcap::daemon
