// The FLANN shortlist: the database motions whose frames are nearest to some frame
// of a query (a whole sequence, or the matcher's live window).
//
// Each query frame asks the index for its k nearest database frames (FrameHits).
// Two rankings of the motions hit by any query frame:
//   kVotes:        a motion's score is the number of hits; most hits first.
//   kNearestBound: a motion's score is sum over query frames of its nearest hit's
//                  distance, or the frame's k-th distance when none of its frames
//                  is among the k; smallest first. With an exact index this is a
//                  lower bound of the motion's DTW (and subsequence DTW) cost: every
//                  query frame is matched to some frame of the motion. Long motions
//                  and motions the query only brushes get no advantage from it, as
//                  they do from votes.
// The shortlist is the best max_motions of them (ties: lower motion index).
// Thread-safety: as FrameIndex.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/match/dtw.h"
#include "lib/match/feature_database.h"
#include "lib/match/frame_index.h"

namespace depthcap {

enum class ShortlistRanking { kVotes, kNearestBound };

// Defaults: chosen on MSR Action3D's train subjects (depthcap eval).
struct ShortlistParams {
  size_t neighbours = 64;   // k per query frame
  size_t max_motions = 16;  // shortlist length
  ShortlistRanking ranking = ShortlistRanking::kNearestBound;
};

// What one query frame's k nearest database frames say about the motions.
struct FrameHits {
  struct Hit {
    uint32_t motion = 0;
    uint32_t votes = 0;    // of the k neighbours, how many are this motion's
    uint64_t nearest = 0;  // squared distance of the nearest of them
  };
  std::vector<Hit> hits;                    // one per motion hit, in motion order
  uint64_t bound = 0;                       // the k-th (farthest returned) distance
  std::vector<uint32_t> nearest_frames;     // the k database frames, nearest first (pose from
                                            // the nearest frames: lib/pose/refine.h)
  std::vector<uint64_t> nearest_distances;  // their squared distances, same order
                                            // (RefinePose's nearest_distances)
};

// The k nearest frames of `frame` (db.dim values), grouped by motion.
FrameHits QueryFrameHits(const FrameIndex& index, const FeatureDatabase& db, const uint16_t* frame, size_t k);

// The shortlist from per-frame hits (any number of frames), into *out (cleared).
void RankMotions(const std::vector<const FrameHits*>& frames, size_t motion_count, const ShortlistParams& params,
                 std::vector<uint32_t>* out);

// Every motion's nearest-bound score (see above) from per-frame hits: out[m] for
// m < motion_count (a motion no frame hit scores the sum of the frames' bounds).
std::vector<uint64_t> NearestBounds(const std::vector<const FrameHits*>& frames, size_t motion_count);

// The exhaustive 1-NN of `query` by DTW (no band) among all of db's motions, found
// without computing most of them: motions are visited in increasing nearest bound
// (k = neighbours) and the search stops at the first whose bound reaches the best
// distance so far. With an exact index (kExactChecks) the result is NearestByDtw's
// over every motion (up to ties between equal distances); with FLANN's approximate trees a missed neighbour can only
// raise a bound, so rarely, a motion is skipped. Returns the motion index (and
// *distance), db.motions.size() when there is none; *visited = motions whose DTW
// was started (optional).
size_t NearestByBound(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query, size_t neighbours,
                      uint64_t* distance, DtwWorkspace* ws, size_t* visited = nullptr);

// The same search for the k nearest motions (stopping when a bound reaches the k-th
// best distance): (distance, motion) pairs into *out, nearest first (ties: lower
// motion first), at most k.
struct MotionDistance {
  uint64_t distance = kDtwInfinity;
  uint32_t motion = 0;
};
void KNearestByBound(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query, size_t neighbours,
                     size_t k, std::vector<MotionDistance>* out, DtwWorkspace* ws, size_t* visited = nullptr);

// Exact lower bounds of FullDtw(query, motion) (no band) of every motion of db, from
// the frame cost matrix: max(sum over query frames of the nearest motion frame's
// cost, sum over motion frames of the nearest query frame's cost), since a DTW path
// visits every row and every column. Needs no index: O(query frames x database
// frames x dim) frame costs, about as many as DTW cells of one exhaustive pass.
std::vector<uint64_t> RowColumnBounds(const SequenceView& query, const FeatureDatabase& db);

// The exact k nearest motions by DTW (no band), visited in increasing RowColumnBounds
// and stopped when a bound reaches the k-th best distance: the exhaustive search's
// result (up to ties) with far fewer DTWs. Output and `visited` as KNearestByBound.
void KNearestByExactBound(const FeatureDatabase& db, const SequenceView& query, size_t k,
                          std::vector<MotionDistance>* out, DtwWorkspace* ws, size_t* visited = nullptr);

// Writes the shortlisted motion indices of a whole query into *out (cleared first).
void Shortlist(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query,
               const ShortlistParams& params, std::vector<uint32_t>* out);

}  // namespace depthcap
