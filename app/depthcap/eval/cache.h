// A file cache of `depthcap eval`'s per-frame data (EvalSequence: descriptors,
// person statistics, ground truth, the live skeleton), so repeated
// runs of the ablation skip segmentation and skeletons (minutes) and take seconds.
//
// Format (this machine's byte order, evaluation only, never shipped): the magic
// "depthcap-eval-cache", a format version, the live skeleton's key ("morphological" or
// the joint model's SHA-256), the sequence count, then per sequence its name, frames
// read and frames, per frame the fields of EvalFrame in order. A cache whose version,
// key or sequence names differ from the ones asked for is not used.
// Thread-safety: pure functions.
#pragma once
#include <string>
#include <vector>

#include "app/depthcap/eval/frames.h"
#include "lib/core/status.h"

namespace depthcap::app {

// Writes `seqs`, whose live skeletons are `live_key`'s, to `path` atomically.
Status SaveEvalCache(const std::string& path, const std::vector<EvalSequence>& seqs, const std::string& live_key);

// The cached data of `wanted` (their names must match the cache's, in order; the
// MsrSequence fields are taken from `wanted`). NotFound when there is no file,
// InvalidArgument when it was written for other sequences, another live skeleton or
// another format,
// Corruption when it is truncated.
Result<std::vector<EvalSequence>> LoadEvalCache(const std::string& path, const std::vector<MsrSequence>& wanted,
                                                const std::string& live_key);

}  // namespace depthcap::app
