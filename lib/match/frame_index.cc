#include "lib/match/frame_index.h"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/version.hpp>
#include <opencv2/flann.hpp>

#include "lib/match/dtw.h"

// FLANN's KDTreeIndex::meanSplit (opencv2/flann/kdtree_index.h), the node split where
// an index build spends nearly all its time, computed the same way in an order that
// keeps partial sums in registers: eight dimensions at a time (two SIMD registers),
// over the node's sampled points, rather than every dimension per point. Each dimension's mean and variance
// are the same float operations in the same order (no reassociation; -ffp-contract=off
// everywhere), so the same split dimension, value and tree: tests/lib/match compares
// the answers with ones recorded from OpenCV's own code. Written for OpenCV 4.x, whose
// KDTreeIndex is unchanged since FLANN 1.6 (checked below).
static_assert(CV_VERSION_MAJOR == 4, "check meanSplit below against this OpenCV's kdtree_index.h");

namespace {

// Four floats in one SIMD register (SSE, NEON), by GCC's and Clang's vector extension:
// each lane's +, -, * are the scalar IEEE operations.
typedef float Float4 __attribute__((vector_size(16)));

Float4 Load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Each dimension k of block_width (4 or 8) from `first` of the sampled rows: FLANN's
// mean (the float sum in row order, divided by the count) and variance (the float sum
// of squared differences from that mean, in row order), with the sums in registers.
template <size_t kRegisters>
void MeanAndVariance(const float* const* rows, int cnt, size_t first, float* mean, float* var) {
  const float n = static_cast<float>(cnt);
  const Float4 divisor = {n, n, n, n};
  Float4 s[kRegisters] = {}, m[kRegisters], v[kRegisters] = {};
  for (int j = 0; j < cnt; ++j) {
    for (size_t r = 0; r < kRegisters; ++r) s[r] += Load4(rows[j] + first + 4 * r);
  }
  for (size_t r = 0; r < kRegisters; ++r) m[r] = s[r] / divisor;
  for (int j = 0; j < cnt; ++j) {
    for (size_t r = 0; r < kRegisters; ++r) {
      const Float4 d = Load4(rows[j] + first + 4 * r) - m[r];
      v[r] += d * d;
    }
  }
  std::memcpy(mean + first, m, sizeof m);
  std::memcpy(var + first, v, sizeof v);
}

}  // namespace

template <>
void cvflann::KDTreeIndex<cvflann::L2<float>>::meanSplit(int* ind, int count, int& index, int& cutfeat, float& cutval) {
  const int cnt = std::min(static_cast<int>(SAMPLE_MEAN) + 1, count);
  const float* rows[SAMPLE_MEAN + 1];
  for (int j = 0; j < cnt; ++j) rows[j] = dataset_[ind[j]];
  size_t k0 = 0;
  for (; k0 + 16 <= veclen_; k0 += 16) MeanAndVariance<4>(rows, cnt, k0, mean_, var_);
  for (; k0 + 4 <= veclen_; k0 += 4) MeanAndVariance<1>(rows, cnt, k0, mean_, var_);
  for (; k0 < veclen_; ++k0) {  // the last dimensions, one at a time
    float sum = 0;
    for (int j = 0; j < cnt; ++j) sum += rows[j][k0];
    const float mean = sum / static_cast<float>(cnt);
    float var = 0;
    for (int j = 0; j < cnt; ++j) {
      const float d = rows[j][k0] - mean;
      var += d * d;
    }
    mean_[k0] = mean;
    var_[k0] = var;
  }
  // The split dimension: one of the RAND_DIM largest variances, drawn with std::rand,
  // as FLANN's selectDivision keeps and draws them (a later equal variance does not
  // displace an earlier one), with the smallest kept one held in a register.
  int num = 0;
  size_t top[RAND_DIM];
  const auto bubble = [&] {
    for (int j = num - 1; j > 0 && var_[top[j]] > var_[top[j - 1]]; --j) std::swap(top[j], top[j - 1]);
  };
  size_t i = 0;
  for (; i < veclen_ && num < RAND_DIM; ++i) {
    top[num++] = i;
    bubble();
  }
  float smallest_kept = var_[top[num - 1]];
  for (; i < veclen_; ++i) {
    if (!(var_[i] > smallest_kept)) continue;
    top[num - 1] = i;
    bubble();
    smallest_kept = var_[top[num - 1]];
  }
  cutfeat = static_cast<int>(top[rand_int(num)]);
  cutval = mean_[cutfeat];
  // From here on FLANN's own code: the partition and the balanced fallback.
  int lim1 = 0, lim2 = 0;
  planeSplit(ind, count, cutfeat, cutval, lim1, lim2);
  if (lim1 > count / 2) {
    index = lim1;
  } else if (lim2 < count / 2) {
    index = lim2;
  } else {
    index = count / 2;
  }
  if ((lim1 == count) || (lim2 == 0)) index = count / 2;
}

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
