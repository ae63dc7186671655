#include "lib/match/matcher.h"

#include <algorithm>

namespace depthcap {

StreamingMatcher::StreamingMatcher(const FeatureDatabase* db, const FrameIndex* index, const MatcherParams& params)
    : db_(db), index_(index), params_(params) {}

void StreamingMatcher::Reset() {
  window_.clear();
  hits_.clear();
  costs_.clear();
}

const uint64_t* StreamingMatcher::CostsOf(size_t i, uint32_t k) {
  std::vector<uint64_t>& costs = costs_[i][k];
  if (costs.empty()) {
    const SequenceView motion = db_->motion(k);
    costs.resize(motion.length);
    for (size_t j = 0; j < motion.length; ++j) costs[j] = FrameCost(window_[i].data(), motion.frame(j), db_->dim);
  }
  return costs.data();
}

void StreamingMatcher::Candidates(std::vector<uint32_t>* out) {
  out->clear();
  if (params_.shortlist.max_motions == 0 || index_ == nullptr) {
    for (uint32_t k = 0; k < db_->motions.size(); ++k) out->push_back(k);
    return;
  }
  std::vector<const FrameHits*> frames;
  for (const FrameHits& h : hits_) frames.push_back(&h);
  RankMotions(frames, db_->motions.size(), params_.shortlist, out);
}

MatchResult StreamingMatcher::Push(const uint16_t* features) {
  const size_t dim = db_->dim;
  window_.emplace_back(features, features + dim);
  FrameHits hit;
  if (index_ != nullptr && params_.shortlist.max_motions > 0) {
    hit = QueryFrameHits(*index_, *db_, features, params_.shortlist.neighbours);
  }
  hits_.push_back(std::move(hit));
  costs_.emplace_back();
  while (window_.size() > std::max<size_t>(1, params_.window)) {
    window_.pop_front();
    hits_.pop_front();
    costs_.pop_front();
  }
  const size_t n = window_.size();
  std::vector<uint32_t> candidates;
  Candidates(&candidates);
  ranked_.clear();
  cost_rows_.resize(n);
  for (uint32_t k : candidates) {
    size_t end = 0;
    const size_t m = db_->motion(k).length;
    for (size_t i = 0; i < n; ++i) cost_rows_[i] = CostsOf(i, k);
    const uint64_t cost = SubsequenceDtwOfCosts(n, m, cost_rows_.data(), &end, &ws_);
    cells_ += n * m;
    if (cost != kDtwInfinity) ranked_.push_back({true, k, static_cast<uint32_t>(end), cost, 0});
  }
  std::stable_sort(ranked_.begin(), ranked_.end(), [](const MatchResult& a, const MatchResult& b) {
    return a.cost < b.cost || (a.cost == b.cost && a.motion < b.motion);
  });
  MatchResult best = ranked_.empty() ? MatchResult{} : ranked_[0];
  MatchResult second = ranked_.size() > 1 ? ranked_[1] : MatchResult{};
  if (best.cost == kDtwInfinity) return {};
  const uint64_t limit = params_.max_cost_per_frame;
  if (limit > 0 && best.cost / n > limit) best.matched = false;
  best.confidence = second.cost == kDtwInfinity || second.cost == 0
                        ? 1.0f
                        : static_cast<float>(1.0 - static_cast<double>(best.cost) / static_cast<double>(second.cost));
  return best;
}

}  // namespace depthcap
