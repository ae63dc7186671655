// depthcap bench --dtw FILE: our DTW on sequences written by tools/dtw-compare, so the
// same integer data can be timed against another DTW implementation in the same run.
//
// FILE (text, whitespace-separated integers):
//   depthcap-dtw-sequences 1
//   COUNT DIM
//   LENGTH v v v ...        one line per sequence: LENGTH x DIM values, 0..65535,
//                           frame after frame
// Every pair i < j gets the eq. 8 distance (sum of squared differences along the best
// warping path, no band; lib/match/dtw.h). With an output path, the distances are
// written as "i j distance" lines, in (i, j) order, for the caller to compare.
// Timing: the whole upper triangle, by the oracle (FullDtw) and by PrunedDtw with no
// band and no bound (two DP rows), best of `repeat` runs in process CPU time, printed
// on stdout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap::app {

struct DtwSequences {
  size_t dim = 0;
  std::vector<std::vector<uint16_t>> values;  // per sequence: length x dim
};

// Corruption (naming the file and what is wrong) on a malformed file.
Result<DtwSequences> ReadDtwSequences(const std::string& path);

// Runs the timing; 0 on success, 1 on an unreadable file or a disagreement between
// the oracle and the pruned search (a bug).
int RunDtwBench(const std::string& path, const std::string& out_path, long repeat);

}  // namespace depthcap::app
