#include "lib/skeleton/live_skeleton.h"

#include "lib/forest/estimate.h"

namespace depthcap {

Result<Skeleton> LiveSkeleton(const DepthFrame& frame, const Mask& mask, const forest::Forest* joint_model,
                              const SkeletonOptions& options, int inference) {
  if (joint_model != nullptr) {
    return forest::EstimateSkeleton(*joint_model, frame, mask, forest::InferenceOptions(inference));
  }
  return MorphologicalSkeleton(frame, mask, options);
}

}  // namespace depthcap
