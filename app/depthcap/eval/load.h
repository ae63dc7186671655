// The sequences `depthcap eval` runs on: each MSR Action3D sequence read, segmented,
// described and skeletonised frame by frame (as enrollment does), or taken from a
// cache file of that work (cache.h).
#pragma once
#include <map>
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

// A joint model and its key for the cache (its SHA-256).
struct LiveModel {
  const forest::Forest* forest = nullptr;
  std::string key;
};

// Every sequence of `seqs`, in their order, so that no frame's live skeleton comes
// from a model that saw its person: a subject with a model in `without` (trained
// without that subject) gets that model's, every other subject `model`'s. Each group
// is loaded as LoadOrCache does, with the cache `cache` + ".without-sN" per such
// subject and `cache` + ".others" for the rest (none when `cache` is empty).
std::vector<EvalSequence> LoadCrossFitted(const std::vector<MsrSequence>& seqs, const LiveModel& model,
                                          const std::map<int, LiveModel>& without, const std::string& cache);

}  // namespace depthcap::app
