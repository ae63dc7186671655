// Whole-sequence action recognition for `depthcap eval` (the paper's protocol: a
// query sequence's action is its 1-NN database motion's by DTW), exhaustive and
// through the FLANN shortlist, with the shortlist's recall of the exhaustive 1-NN
// and the time of each; plus the action voted by the streaming matcher's per-frame
// best motions (setup.h).
#pragma once
#include <array>
#include <vector>

#include "app/depthcap/eval/setup.h"
#include "lib/match/dtw.h"
#include "lib/match/shortlist.h"

namespace depthcap::app {

struct ActionResult {
  long queries = 0, right_full = 0, right_short = 0, right_votes = 0, recalled = 0;
  std::array<long, 3> right_knn{};             // shortlist + DTW, k-NN vote over k = 3, 5, 7 motions
  double seconds_full = 0, seconds_short = 0;  // summed over the queries
  long visited = 0;                            // motions whose DTW was started on the shortlist path
  std::vector<std::vector<int>> confusion;     // [truth][predicted] 0..20, shortlist path
  DtwStats dtw;                                // of the exhaustive 1-NN
  double acc_full() const { return Share(right_full); }
  double acc_short() const { return Share(right_short); }
  double acc_votes() const { return Share(right_votes); }
  double acc_knn(size_t i) const { return Share(right_knn[i]); }
  double recall() const { return queries ? static_cast<double>(recalled) / static_cast<double>(queries) : 0; }
  double Share(long n) const { return queries ? 100.0 * static_cast<double>(n) / static_cast<double>(queries) : 0; }
};

// Every sequence of `test` (with frames) against `setup`; `streams` (optional, same
// order as test) gives the streaming votes. `full` = false skips the exhaustive 1-NN
// (then recall is not measured). sp.max_motions = 0: the bound-ordered exact search
// (KNearestByBound; neighbours 0: KNearestByExactBound, no index) instead of a
// fixed-length shortlist, stopped at the `exact_k`-th best distance (the k-NN vote
// needs 7; 1 finds the 1-NN alone, the fewest DTWs).
// `exhaustive` (optional): the exhaustive 1-NN per query, filled when empty and
// reused when not (then seconds_full stays 0).
ActionResult RecogniseActions(const MatchSetup& setup, const std::vector<const EvalSequence*>& test,
                              const ShortlistParams& sp, const std::vector<StreamedSequence>* streams, bool full,
                              std::vector<size_t>* exhaustive = nullptr, size_t exact_k = 7);

}  // namespace depthcap::app
