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
    out.nearest_distances.push_back(dist[r]);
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

std::vector<uint64_t> NearestBounds(const std::vector<const FrameHits*>& frames, size_t motion_count) {
  uint64_t floor = 0;
  for (const FrameHits* f : frames) floor = SaturatingAdd(floor, f->bound);
  std::vector<uint64_t> out(motion_count, floor);
  for (const FrameHits* f : frames) {
    for (const FrameHits::Hit& h : f->hits) out[h.motion] -= f->bound - std::min(h.nearest, f->bound);
  }
  return out;
}

namespace {

// The k best of `order` by DTW, visited in order while bound < the k-th best distance.
void VisitInOrder(const FeatureDatabase& db, const SequenceView& query, const std::vector<uint64_t>& bound, size_t k,
                  std::vector<MotionDistance>* out, DtwWorkspace* ws, size_t* visited) {
  out->clear();
  std::vector<uint32_t> order(db.motions.size());
  for (uint32_t m = 0; m < order.size(); ++m) order[m] = m;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return bound[a] < bound[b]; });
  auto before = [](const MotionDistance& a, const MotionDistance& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.motion < b.motion);
  };
  size_t started = 0;
  for (uint32_t m : order) {
    const uint64_t limit = out->size() < k ? kDtwInfinity : out->back().distance;
    if (k == 0 || bound[m] >= limit) break;
    ++started;
    const uint64_t d = PrunedDtw(query, db.motion(m), kNoBand, limit, ws);
    if (d == kDtwInfinity) continue;
    out->insert(std::upper_bound(out->begin(), out->end(), MotionDistance{d, m}, before), {d, m});
    if (out->size() > k) out->pop_back();
  }
  if (visited) *visited = started;
}

}  // namespace

void KNearestByBound(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query, size_t neighbours,
                     size_t k, std::vector<MotionDistance>* out, DtwWorkspace* ws, size_t* visited) {
  std::vector<FrameHits> hits;
  for (size_t i = 0; i < query.length; ++i) hits.push_back(QueryFrameHits(index, db, query.frame(i), neighbours));
  std::vector<const FrameHits*> frames;
  for (const FrameHits& h : hits) frames.push_back(&h);
  VisitInOrder(db, query, NearestBounds(frames, db.motions.size()), k, out, ws, visited);
}

std::vector<uint64_t> RowColumnBounds(const SequenceView& query, const FeatureDatabase& db) {
  std::vector<uint64_t> out(db.motions.size(), 0);
  std::vector<uint64_t> row;
  for (size_t m = 0; m < db.motions.size(); ++m) {
    const SequenceView ref = db.motion(m);
    row.assign(query.length, kDtwInfinity);
    uint64_t columns = 0;
    for (size_t j = 0; j < ref.length; ++j) {
      uint64_t col = kDtwInfinity;
      for (size_t i = 0; i < query.length; ++i) {
        const uint64_t c = FrameCost(query.frame(i), ref.frame(j), query.dim);
        col = std::min(col, c);
        row[i] = std::min(row[i], c);
      }
      columns = SaturatingAdd(columns, col);
    }
    uint64_t rows = 0;
    for (uint64_t r : row) rows = SaturatingAdd(rows, r);
    out[m] = query.length == 0 || ref.length == 0 ? kDtwInfinity : std::max(rows, columns);
  }
  return out;
}

void KNearestByExactBound(const FeatureDatabase& db, const SequenceView& query, size_t k,
                          std::vector<MotionDistance>* out, DtwWorkspace* ws, size_t* visited) {
  VisitInOrder(db, query, RowColumnBounds(query, db), k, out, ws, visited);
}

size_t NearestByBound(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query, size_t neighbours,
                      uint64_t* distance, DtwWorkspace* ws, size_t* visited) {
  std::vector<MotionDistance> best;
  KNearestByBound(index, db, query, neighbours, 1, &best, ws, visited);
  if (distance) *distance = best.empty() ? kDtwInfinity : best[0].distance;
  return best.empty() ? db.motions.size() : best[0].motion;
}

void Shortlist(const FrameIndex& index, const FeatureDatabase& db, const SequenceView& query,
               const ShortlistParams& params, std::vector<uint32_t>* out) {
  std::vector<FrameHits> hits;
  hits.reserve(query.length);
  for (size_t i = 0; i < query.length; ++i)
    hits.push_back(QueryFrameHits(index, db, query.frame(i), params.neighbours));
  std::vector<const FrameHits*> frames;
  for (const FrameHits& h : hits) frames.push_back(&h);
  RankMotions(frames, db.motions.size(), params, out);
}

}  // namespace depthcap
