#include "lib/match/frame_index.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/flann.hpp>

#include "lib/match/dtw.h"

namespace depthcap {

using FlannL2 = cv::flann::GenericIndex<cvflann::L2<float>>;

struct FrameIndex::Impl {
  std::vector<uint16_t> points;  // the copy the exact re-ranking reads
  size_t count = 0;
  size_t dim = 0;
  FrameIndexParams params;
  cv::Mat features;  // CV_32F, count x dim; FLANN reads it in place
  std::unique_ptr<FlannL2> flann;
  mutable std::vector<int> found;
  mutable std::vector<float> found_dist;
  mutable std::vector<float> query;
};

FrameIndex::FrameIndex() : impl_(std::make_unique<Impl>()) {}
FrameIndex::~FrameIndex() = default;
FrameIndex::FrameIndex(FrameIndex&&) noexcept = default;
FrameIndex& FrameIndex::operator=(FrameIndex&&) noexcept = default;

void FrameIndex::Build(const uint16_t* points, size_t count, size_t dim, const FrameIndexParams& params) {
  auto impl = std::make_unique<Impl>();
  impl->params = params;
  if (count > 0 && dim > 0) {
    impl->count = count;
    impl->dim = dim;
    impl->points.assign(points, points + count * dim);
    impl->features.create(static_cast<int>(count), static_cast<int>(dim), CV_32F);
    for (size_t i = 0; i < count * dim; ++i) impl->features.ptr<float>()[i] = static_cast<float>(points[i]);
    // FLANN's "exact" kd search is not exact (its branch bound counts a dimension split
    // twice on one path; tests/lib/match caught misses), so exact queries scan all points.
    if (params.checks != kExactChecks) {
      cvflann::seed_random(params.seed);
      impl->flann = std::make_unique<FlannL2>(impl->features, cvflann::KDTreeIndexParams(std::max(1, params.trees)));
    }
  }
  impl_ = std::move(impl);
}

size_t FrameIndex::size() const { return impl_->count; }
size_t FrameIndex::dim() const { return impl_->dim; }

size_t FrameIndex::Knn(const uint16_t* query, size_t k, uint32_t* indices, uint64_t* distances) const {
  Impl& im = *impl_;
  k = std::min(k, im.count);
  if (k == 0) return 0;
  if (!im.flann) return BruteForceKnn(im.points.data(), im.count, im.dim, query, k, indices, distances);
  im.query.assign(query, query + im.dim);
  im.found.assign(k, -1);
  im.found_dist.assign(k, 0.0f);
  const cvflann::SearchParams search(im.params.checks);
  im.flann->knnSearch(im.query, im.found, im.found_dist, static_cast<int>(k), search);
  std::vector<std::pair<uint64_t, uint32_t>> ranked;
  ranked.reserve(k);
  for (int f : im.found) {
    if (f < 0 || static_cast<size_t>(f) >= im.count) continue;
    const size_t i = static_cast<size_t>(f);
    ranked.emplace_back(FrameCost(query, im.points.data() + i * im.dim, im.dim), static_cast<uint32_t>(i));
  }
  std::sort(ranked.begin(), ranked.end());
  ranked.erase(std::unique(ranked.begin(), ranked.end()), ranked.end());
  for (size_t r = 0; r < ranked.size(); ++r) {
    indices[r] = ranked[r].second;
    distances[r] = ranked[r].first;
  }
  return ranked.size();
}

size_t BruteForceKnn(const uint16_t* points, size_t count, size_t dim, const uint16_t* query, size_t k,
                     uint32_t* indices, uint64_t* distances) {
  std::vector<std::pair<uint64_t, uint32_t>> all(count);
  for (size_t i = 0; i < count; ++i) all[i] = {FrameCost(query, points + i * dim, dim), static_cast<uint32_t>(i)};
  k = std::min(k, count);
  std::partial_sort(all.begin(), all.begin() + static_cast<long>(k), all.end());
  for (size_t r = 0; r < k; ++r) {
    indices[r] = all[r].second;
    distances[r] = all[r].first;
  }
  return k;
}

}  // namespace depthcap
