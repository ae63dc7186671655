// The FLANN shortlist: the database motions whose frames are nearest to some frame
// of a query (a whole sequence, or the matcher's live window).
//
// Each query frame asks the index for its k nearest database frames; a motion's score
// is the number of such hits. The shortlist is the motions with the most hits
// (at most max_motions; ties: lower motion index), in decreasing score.
// Thread-safety: as FrameIndex.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/match/dtw.h"
#include "lib/match/feature_database.h"
#include "lib/match/frame_index.h"

namespace depthcap {

struct ShortlistParams {
  size_t neighbours = 8;    // k per query frame
  size_t max_motions = 16;  // shortlist length
};

// Writes the shortlisted motion indices into *out (cleared first).
void Shortlist(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query,
               const ShortlistParams& params, std::vector<uint32_t>* out);

}  // namespace depthcap
