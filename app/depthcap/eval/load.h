// The sequences `depthcap eval` runs on: each MSR Action3D sequence read, segmented,
// described and skeletonised frame by frame (as enrollment does), or taken from a
// cache file of that work (cache.h).
#pragma once
#include <string>
#include <vector>

#include "app/depthcap/eval/frames.h"
#include "lib/core/status.h"
#include "lib/io/msr_action3d.h"

namespace depthcap::app {

// One sequence's frames with a segmented person and an outline, in order; an error
// naming the file when the depth or skeleton file cannot be read.
Status LoadSequence(const MsrSequence& seq, EvalSequence* out);

// Every sequence of `seqs` (two at a time, with progress on a terminal), from `cache`
// when it holds exactly these sequences; otherwise read and computed, and written to
// `cache` (when named) for the next run. A sequence that cannot be read is reported
// on stderr and left without frames.
std::vector<EvalSequence> LoadOrCache(const std::vector<MsrSequence>& seqs, const std::string& cache);

}  // namespace depthcap::app
