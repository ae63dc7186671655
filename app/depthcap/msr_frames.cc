#include "app/depthcap/msr_frames.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace depthcap::app {

bool ForEachMsrFrame(const char* command, const MsrSequence& seq, size_t step,
                     const std::function<void(const DepthFrame& frame, const Skeleton& truth)>& visit) {
  Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
  Result<std::vector<MsrSkeleton>> truth = ReadMsrSkeletons(seq.skeleton_path);
  for (const Status& s : {depth.status(), truth.status()}) {
    if (!s.ok()) std::fprintf(stderr, "depthcap %s: %s\n", command, s.ToString().c_str());
  }
  if (!depth.ok() || !truth.ok()) return false;
  const size_t frames = std::min(depth->frames.size(), truth->size());
  for (size_t i = 0; i < frames; i += step) {
    const DepthFrame& frame = depth->frames[i];
    visit(frame, MsrToSkeleton((*truth)[i], frame.intrinsics));
  }
  return true;
}

}  // namespace depthcap::app
