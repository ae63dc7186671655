#include "lib/match/matcher.h"

#include <algorithm>

namespace depthcap {

StreamingMatcher::StreamingMatcher(const FeatureDatabase* db, const FrameIndex* index, const MatcherParams& params)
    : db_(db), index_(index), params_(params) {}

void StreamingMatcher::Reset() {
  window_.clear();
  hits_.clear();
}

void StreamingMatcher::Candidates(std::vector<uint32_t>* out) {
  out->clear();
  if (params_.shortlist.max_motions == 0 || index_ == nullptr) {
    for (uint32_t k = 0; k < db_->motions.size(); ++k) out->push_back(k);
    return;
  }
  std::vector<uint32_t> votes(db_->motions.size(), 0);
  for (const std::vector<uint32_t>& h : hits_) {
    for (uint32_t k : h) ++votes[k];
  }
  for (uint32_t k = 0; k < votes.size(); ++k) {
    if (votes[k] > 0) out->push_back(k);
  }
  std::stable_sort(out->begin(), out->end(), [&](uint32_t a, uint32_t b) { return votes[a] > votes[b]; });
  if (out->size() > params_.shortlist.max_motions) out->resize(params_.shortlist.max_motions);
}

MatchResult StreamingMatcher::Push(const uint16_t* features) {
  const size_t dim = db_->dim;
  window_.emplace_back(features, features + dim);
  std::vector<uint32_t> hit;
  if (index_ != nullptr && params_.shortlist.max_motions > 0) {
    std::vector<uint32_t> found(params_.shortlist.neighbours);
    std::vector<uint64_t> dist(params_.shortlist.neighbours);
    const size_t got = index_->Knn(features, found.size(), found.data(), dist.data());
    for (size_t r = 0; r < got; ++r) hit.push_back(db_->motion_of[found[r]]);
  }
  hits_.push_back(std::move(hit));
  while (window_.size() > std::max<size_t>(1, params_.window)) {
    window_.pop_front();
    hits_.pop_front();
  }
  flat_.clear();
  for (const std::vector<uint16_t>& f : window_) flat_.insert(flat_.end(), f.begin(), f.end());
  const SequenceView query{flat_.data(), window_.size(), dim};
  std::vector<uint32_t> candidates;
  Candidates(&candidates);
  MatchResult best, second;
  for (uint32_t k : candidates) {
    size_t end = 0;
    const SequenceView motion = db_->motion(k);
    const uint64_t cost = SubsequenceDtw(query, motion, &end, &ws_);
    cells_ += query.length * motion.length;
    if (cost < best.cost) {
      second = best;
      best = {true, k, static_cast<uint32_t>(end), cost, 0};
    } else if (cost < second.cost) {
      second.cost = cost;
    }
  }
  if (best.cost == kDtwInfinity) return {};
  const uint64_t limit = params_.max_cost_per_frame;
  if (limit > 0 && best.cost / query.length > limit) best.matched = false;
  best.confidence = second.cost == kDtwInfinity || second.cost == 0
                        ? 1.0f
                        : static_cast<float>(1.0 - static_cast<double>(best.cost) / static_cast<double>(second.cost));
  return best;
}

}  // namespace depthcap
