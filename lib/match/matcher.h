// StreamingMatcher: for every new live frame, the database motion and frame that best
// explain the recent live frames (the daemon's per-frame matching step).
//
// Per pushed frame: the live window is the last `window` frames; the FLANN shortlist
// of the window (shortlist.h) names candidate motions; subsequence DTW (open begin
// and end in the motion, dtw.h) of the window against each candidate gives its cost
// and the motion frame aligned with the newest live frame. Cost per live frame is
// bounded: window x (sum of shortlisted motion lengths) DTW cells plus window x
// neighbours index queries (each live frame's neighbours are cached, so only the new
// frame queries the index). A live frame's frame costs c(i, j) against a motion are
// computed once and kept while it stays in the window: with a steady shortlist each
// push computes only the newest frame's.
//
// No match: when the best cost per window frame exceeds max_cost_per_frame (0 = no
// limit), or the database is empty. Confidence in [0, 1]: 1 - best / second-best
// cost among the other candidate motions.
//
// The database and index must outlive the matcher. Thread-safety: one thread.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "lib/match/dtw.h"
#include "lib/match/feature_database.h"
#include "lib/match/frame_index.h"
#include "lib/match/shortlist.h"

namespace depthcap {

struct MatcherParams {
  size_t window = 8;                // live frames matched together
  ShortlistParams shortlist;        // max_motions = 0: every motion (no index)
  uint64_t max_cost_per_frame = 0;  // no-match threshold, squared feature units
};

struct MatchResult {
  bool matched = false;
  uint32_t motion = 0;           // index into the FeatureDatabase's motions
  uint32_t frame = 0;            // frame within that motion, aligned with the newest live frame
  uint64_t cost = kDtwInfinity;  // subsequence DTW cost of the window
  float confidence = 0;          // 0 = a tie with the runner-up, 1 = no runner-up
};

class StreamingMatcher {
 public:
  StreamingMatcher(const FeatureDatabase* db, const FrameIndex* index, const MatcherParams& params);
  // Adds the newest live frame (db->dim values) and matches the window.
  MatchResult Push(const uint16_t* features);
  // Forgets the window (the person left).
  void Reset();
  uint64_t cells() const { return cells_; }  // DTW cells computed so far
  // Every candidate motion of the last Push with its cost and aligned frame, by
  // increasing cost (ties: lower motion index); the first is Push's result. For
  // pose from the top-k motions (lib/pose/refine.h).
  const std::vector<MatchResult>& ranked() const { return ranked_; }
  // The newest live frame's nearest database frames (empty without the shortlist).
  const FrameHits& newest_hits() const { return hits_.back(); }

 private:
  void Candidates(std::vector<uint32_t>* out);
  // c(i, j) of window frame i against every frame j of motion k, computed once.
  const uint64_t* CostsOf(size_t i, uint32_t k);

  const FeatureDatabase* db_;
  const FrameIndex* index_;
  MatcherParams params_;
  std::deque<std::vector<uint16_t>> window_;
  std::deque<FrameHits> hits_;  // per window frame: its neighbours, by motion
  // per window frame: its frame costs against the motions matched while it was in it
  std::deque<std::unordered_map<uint32_t, std::vector<uint64_t>>> costs_;
  std::vector<const uint64_t*> cost_rows_;
  std::vector<MatchResult> ranked_;
  DtwWorkspace ws_;
  uint64_t cells_ = 0;
};

}  // namespace depthcap
