// A small learned joint estimator for the tests of the modules that use one (store,
// enrollment, pipeline, daemon): trained on the synthetic performer's built-in motions
// with their exact joints (tests/lib/forest/synthetic_frames.h), 2 trees of depth 10.
// Deterministic; trained once per process (about a second). Header-only.
#pragma once

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "lib/forest/model_bytes.h"
#include "lib/forest/rng.h"
#include "lib/forest/train.h"
#include "tests/lib/forest/synthetic_frames.h"

namespace depthcap::testing {

inline const forest::Forest& SmallJointModel() {
  static const forest::Forest model = [] {
    const std::vector<forest::testing::SyntheticFrame> frames = forest::testing::RenderFrames(6, 0.25, 21);
    forest::TrainingSet set;
    for (size_t i = 0; i < frames.size(); ++i) {
      set.AddFrame(frames[i].frame, frames[i].mask, frames[i].truth, 120, forest::SubSeed(3, i));
    }
    forest::TrainOptions o;
    o.trees = 2;
    o.max_depth = 10;
    o.features = 30;
    o.min_leaf = 8;
    Result<forest::Forest> trained = forest::TrainForest(set, o);
    REQUIRE(trained.ok());
    return *trained;
  }();
  return model;
}

// SmallJointModel() as model bytes, what a database stores.
inline std::vector<uint8_t> SmallJointModelBytes() { return forest::SerializeForest(SmallJointModel()); }

}  // namespace depthcap::testing
