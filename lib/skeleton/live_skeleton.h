// The live skeleton of a segmented person: the learned joint estimator's
// (forest::EstimateSkeleton) when a joint model is given, else the morphological
// skeleton. The one rule by which enrollment stores a frame's live skeleton and the
// live pipeline makes a live frame's, so the matcher compares like with like.
//
// Thread-safety: a pure function.
#pragma once

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/forest/estimate.h"
#include "lib/forest/forest.h"
#include "lib/skeleton/morphological_skeleton.h"

namespace depthcap {

// Errors as EstimateSkeleton's or MorphologicalSkeleton's; `options` is the
// morphological skeleton's, `inference` the one the joint model is run as (a
// database's: the one its frames' live skeletons were made by; REQUIRES
// forest::kOldestInference <= inference <= forest::kInferenceVersion).
Result<Skeleton> LiveSkeleton(const DepthFrame& frame, const Mask& mask, const forest::Forest* joint_model,
                              const SkeletonOptions& options = {}, int inference = forest::kInferenceVersion);

}  // namespace depthcap
