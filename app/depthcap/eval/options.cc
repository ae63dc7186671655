#include "app/depthcap/eval/options.h"

namespace depthcap::app {

EvalConfig DefaultEvalConfig() {
  EvalConfig cfg;
  cfg.spec.set = FeatureSet::kBody;
  cfg.mp.window = 8;
  cfg.mp.shortlist = {64, 16, ShortlistRanking::kNearestBound};
  cfg.action_sp = cfg.mp.shortlist;
  return cfg;
}

}  // namespace depthcap::app
