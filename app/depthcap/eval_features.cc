#include "app/depthcap/eval_features.h"

namespace depthcap::app {

std::vector<uint16_t> FrameFeatures(const EvalFrame& f, FeatureSet set, double weight, double fy) {
  const std::vector<uint16_t>* fd = set == FeatureSet::kPaper ? &f.fd_paper : &f.fd_both;
  return depthcap::FrameFeatures({fd, f.stats, f.has_morph ? &f.morph : nullptr}, {set, weight, fy});
}

}  // namespace depthcap::app
