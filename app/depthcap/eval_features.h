// Per-frame data of `depthcap eval`, cached in memory, and the feature vectors built
// from it for each variant of the ablation.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/features.h"
#include "lib/store/motion.h"

namespace depthcap::app {

struct EvalFrame {
  std::vector<uint16_t> fd_paper;  // M=128, K=16, positive k (the paper's)
  std::vector<uint16_t> fd_both;   // M=128, K=16, both signs
  StoredPersonStats stats;
  Skeleton truth;                  // ground truth, mm
  Skeleton morph;                  // the live morphological skeleton
  bool has_morph = false;
};

struct EvalSequence {
  MsrSequence seq;
  std::vector<EvalFrame> frames;   // frames with a person and an outline, in order
  size_t frames_read = 0;
};

// The frame's feature vector for `set` (lib/match/features.h): the paper's descriptor
// for kPaper, the both-signs one otherwise, and the live skeleton where there is one.
std::vector<uint16_t> FrameFeatures(const EvalFrame& f, FeatureSet set, double weight, double fy);

}  // namespace depthcap::app
