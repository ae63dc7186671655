#include "lib/match/shortlist.h"

#include <algorithm>

namespace depthcap {

void Shortlist(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query,
               const ShortlistParams& params, std::vector<uint32_t>* out) {
  out->clear();
  std::vector<uint32_t> votes(db.motions.size(), 0);
  std::vector<uint32_t> found(params.neighbours);
  std::vector<uint64_t> dist(params.neighbours);
  for (size_t i = 0; i < query.length; ++i) {
    const size_t got = index.Knn(query.frame(i), params.neighbours, found.data(), dist.data());
    for (size_t r = 0; r < got; ++r) ++votes[db.motion_of[found[r]]];
  }
  for (uint32_t k = 0; k < votes.size(); ++k) {
    if (votes[k] > 0) out->push_back(k);
  }
  std::stable_sort(out->begin(), out->end(), [&](uint32_t a, uint32_t b) { return votes[a] > votes[b]; });
  if (out->size() > params.max_motions) out->resize(params.max_motions);
}

}  // namespace depthcap
