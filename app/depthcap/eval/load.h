// The sequences `depthcap eval` runs on: each MSR Action3D sequence read, segmented,
// described and skeletonised frame by frame (as enrollment does), or taken from a
// cache file of that work (cache.h).
#pragma once
#include <string>
#include <vector>

#include "app/depthcap/eval/frames.h"
#include "lib/core/status.h"
#include "lib/forest/forest.h"
#include "lib/io/msr_action3d.h"

namespace depthcap::app {

// One sequence's frames with a segmented person and an outline, in order, their live
// skeleton the joint model's (lib/forest) when one is given, else the morphological
// one; an error naming the file when the depth or skeleton file cannot be read.
Status LoadSequence(const MsrSequence& seq, const forest::Forest* joint_model, EvalSequence* out);

// Every sequence of `seqs` (two at a time, with progress on a terminal), from `cache`
// when it holds exactly these sequences with live skeletons of `live_key` (cache.h);
// otherwise read and computed, and written to `cache` (when named) for the next run.
// A sequence that cannot be read is reported on stderr and left without frames.
std::vector<EvalSequence> LoadOrCache(const std::vector<MsrSequence>& seqs, const forest::Forest* joint_model,
                                      const std::string& live_key, const std::string& cache);

}  // namespace depthcap::app
