#include "lib/match/shortlist.h"

#include <algorithm>

namespace depthcap {

FrameHits QueryFrameHits(const FrameIndex& index, const FeatureDatabase& db, const uint16_t* frame, size_t k) {
  FrameHits out;
  std::vector<uint32_t> found(k);
  std::vector<uint64_t> dist(k);
  const size_t got = index.Knn(frame, k, found.data(), dist.data());
  for (size_t r = 0; r < got; ++r) {
    out.nearest_frames.push_back(found[r]);
    const uint32_t m = db.motion_of[found[r]];
    auto it = std::lower_bound(out.hits.begin(), out.hits.end(), m,
                               [](const FrameHits::Hit& h, uint32_t v) { return h.motion < v; });
    if (it == out.hits.end() || it->motion != m) it = out.hits.insert(it, {m, 0, dist[r]});
    ++it->votes;
    it->nearest = std::min(it->nearest, dist[r]);
  }
  out.bound = got > 0 ? dist[got - 1] : 0;
  return out;
}

void RankMotions(const std::vector<const FrameHits*>& frames, size_t motion_count, const ShortlistParams& params,
                 std::vector<uint32_t>* out) {
  out->clear();
  std::vector<uint64_t> votes(motion_count, 0);
  for (const FrameHits* f : frames) {
    for (const FrameHits::Hit& h : f->hits) votes[h.motion] += h.votes;
  }
  for (uint32_t k = 0; k < motion_count; ++k) {
    if (votes[k] > 0) out->push_back(k);
  }
  if (params.ranking == ShortlistRanking::kVotes) {
    std::stable_sort(out->begin(), out->end(), [&](uint32_t a, uint32_t b) { return votes[a] > votes[b]; });
  } else {
    // score = sum of every frame's bound - sum over hit frames of (bound - nearest); the
    // first sum is the same for every motion, so the largest saving ranks first.
    std::vector<uint64_t> saving(motion_count, 0);
    for (const FrameHits* f : frames) {
      for (const FrameHits::Hit& h : f->hits) saving[h.motion] += f->bound - std::min(h.nearest, f->bound);
    }
    std::stable_sort(out->begin(), out->end(), [&](uint32_t a, uint32_t b) { return saving[a] > saving[b]; });
  }
  if (out->size() > params.max_motions) out->resize(params.max_motions);
}

void Shortlist(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query,
               const ShortlistParams& params, std::vector<uint32_t>* out) {
  std::vector<FrameHits> hits;
  hits.reserve(query.length);
  for (size_t i = 0; i < query.length; ++i) hits.push_back(QueryFrameHits(index, db, query.frame(i), params.neighbours));
  std::vector<const FrameHits*> frames;
  for (const FrameHits& h : hits) frames.push_back(&h);
  RankMotions(frames, db.motions.size(), params, out);
}

}  // namespace depthcap
