// Per-frame data of `depthcap eval`, kept in memory (and in a file: cache.h); the
// feature vectors built from it are LiveFeatures() and BuildSetup() (setup.h).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/features.h"
#include "lib/pose/silhouette.h"
#include "lib/store/motion.h"

namespace depthcap::app {

struct EvalFrame {
  std::vector<uint16_t> fd_paper;  // M=128, K=16, positive k (the paper's)
  std::vector<uint16_t> fd_both;   // M=128, K=16, both signs
  std::vector<uint16_t> fd_proj;   // side + top projections (lib/descriptor/projection.h;
                                   // kProjectionDescriptor each), empty when not found
  StoredPersonStats stats;
  Skeleton truth;  // ground truth, mm
  Skeleton live;   // the live skeleton (the joint model's, else the morphological one)
  bool has_live = false;
  PersonView view;  // the person at 1/kEvalViewStep resolution (silhouette.h)
};

inline constexpr int kEvalViewStep = ViewStepFor(kMsrWidth);                   // 2: 160 x 120 cells for MSR's 320 x 240
inline const Intrinsics kEvalK = Intrinsics::KinectV1(kMsrWidth, kMsrHeight);  // MSR Action3D's camera

struct EvalSequence {
  MsrSequence seq;
  std::vector<EvalFrame> frames;  // frames with a person and an outline, in order
  size_t frames_read = 0;
};

}  // namespace depthcap::app
