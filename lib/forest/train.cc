#include "lib/forest/train.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>

#include "lib/fixed/fixed.h"
#include "lib/forest/estimate.h"
#include "lib/forest/rng.h"

namespace depthcap::forest {
namespace {

using fixed::RoundingDivide;

int16_t ClampMm(int64_t v) { return static_cast<int16_t>(std::clamp<int64_t>(v, -32767, 32767)); }

// Shared between the tree builders: the progress count and its reporting.
struct ProgressShare {
  const TrainProgress* report = nullptr;
  std::mutex mutex;
  size_t done = 0, total = 0;

  void Add(size_t n) {
    if (report == nullptr || !*report) return;
    std::lock_guard<std::mutex> lock(mutex);
    done += n;
    (*report)(done, total);
  }
};

class TreeBuilder {
 public:
  TreeBuilder(const TrainingSet& set, const TrainOptions& o, uint64_t seed, ProgressShare* progress)
      : set_(set), o_(o), rng_(seed), progress_(progress) {}

  Tree Build() {
    order_.resize(set_.size());
    for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<uint32_t>(i);
    const int32_t root = Grow(0, order_.size(), 0);
    if (root < 0) tree_.nodes.clear();  // the root is a leaf (leaf 0)
    return std::move(tree_);
  }

 private:
  struct Split {
    DepthFeature feature;
    int32_t threshold = 0;
    double gain = -1;
  };

  int32_t FeatureOf(uint32_t s, const DepthFeature& f) const {
    const TrainingSet::Sample& x = set_.sample(s);
    return FeatureValue(set_.patch(x.patch), f, x.origin());
  }

  DepthFeature RandomFeature() {
    DepthFeature f;
    const int32_t r = o_.max_offset;
    f.ux = static_cast<int32_t>(rng_.Between(-r, r));
    f.uy = static_cast<int32_t>(rng_.Between(-r, r));
    if (rng_.Below(2) == 0) {  // half the features compare with the pixel itself
      f.vx = static_cast<int32_t>(rng_.Between(-r, r));
      f.vy = static_cast<int32_t>(rng_.Between(-r, r));
    }
    return f;
  }

  // Returns the child code: a node index, or ~leaf.
  int32_t Grow(size_t begin, size_t end, int depth) {
    const size_t n = end - begin;
    if (depth >= o_.max_depth || n < 2 * static_cast<size_t>(o_.min_leaf)) return MakeLeaf(begin, end);
    const Split best = ChooseSplit(begin, end);
    if (best.gain <= 0) return MakeLeaf(begin, end);
    const size_t mid = Partition(begin, end, best);
    if (mid == begin || mid == end) return MakeLeaf(begin, end);
    const size_t at = tree_.nodes.size();
    tree_.nodes.push_back({best.feature, best.threshold, {0, 0}});
    const int32_t left = Grow(begin, mid, depth + 1);
    const int32_t right = Grow(mid, end, depth + 1);
    tree_.nodes[at].children[0] = left;
    tree_.nodes[at].children[1] = right;
    return static_cast<int32_t>(at);
  }

  // Stable: the order within each side is kept (no library algorithm whose order
  // could differ between standard libraries).
  size_t Partition(size_t begin, size_t end, const Split& s) {
    scratch_.clear();
    size_t out = begin;
    for (size_t i = begin; i < end; ++i) {
      if (FeatureOf(order_[i], s.feature) < s.threshold)
        order_[out++] = order_[i];
      else
        scratch_.push_back(order_[i]);
    }
    std::copy(scratch_.begin(), scratch_.end(), order_.begin() + static_cast<std::ptrdiff_t>(out));
    return out;
  }

  // Sum over joints of |S_j|^2 / n (the part of the sum of squared deviations a
  // split changes) for the offset sums `a`, or `a` minus `b` when b is given, of n
  // pixels.
  static double Score(const int64_t* a, const int64_t* b, size_t n) {
    double score = 0;
    for (size_t j = 0; j < kJointCount; ++j) {
      double s2 = 0;
      for (size_t d = 3 * j; d < 3 * j + 3; ++d) {
        const double v = static_cast<double>(a[d] - (b != nullptr ? b[d] : 0));
        s2 += v * v;
      }
      score += s2 / static_cast<double>(n);
    }
    return score;
  }

  Split ChooseSplit(size_t begin, size_t end) {
    const size_t n = end - begin;
    const size_t m = std::min(n, static_cast<size_t>(o_.split_sample_cap));
    sub_.resize(m);
    for (size_t i = 0; i < m; ++i) sub_[i] = n > m ? order_[begin + rng_.Below(n)] : order_[begin + i];
    // The subset's offsets, contiguous, and their total.
    row_.resize(m * kOffsetDims);
    std::array<int64_t, kOffsetDims> total{};
    for (size_t i = 0; i < m; ++i) {
      const int16_t* o = set_.offsets(sub_[i]);
      for (size_t d = 0; d < kOffsetDims; ++d) row_[i * kOffsetDims + d] = o[d], total[d] += o[d];
    }
    const size_t nf = static_cast<size_t>(o_.features), nt = static_cast<size_t>(o_.thresholds);
    features_.resize(nf);
    for (DepthFeature& f : features_) f = RandomFeature();
    values_.resize(nf * m);
    for (size_t i = 0; i < m; ++i) {  // sample outer: its patch stays in cache
      const TrainingSet::Sample& x = set_.sample(sub_[i]);
      const DepthPatch& p = set_.patch(x.patch);
      const ProbeOrigin origin = x.origin();
      for (size_t f = 0; f < nf; ++f) values_[f * m + i] = FeatureValue(p, features_[f], origin);
    }
    const size_t min_side = std::max<size_t>(1, static_cast<size_t>(o_.min_leaf) * m / n);
    Split best;
    thresholds_.resize(nt);
    bins_.resize((nt + 1) * kOffsetDims);
    counts_.resize(nt + 1);
    const double base = Score(total.data(), nullptr, m);
    for (size_t f = 0; f < nf; ++f) {
      const int32_t* val = values_.data() + f * m;
      for (size_t t = 0; t < nt; ++t) thresholds_[t] = val[rng_.Below(m)];
      std::sort(thresholds_.begin(), thresholds_.end());
      std::fill(bins_.begin(), bins_.end(), 0);
      std::fill(counts_.begin(), counts_.end(), 0);
      for (size_t i = 0; i < m; ++i) {
        size_t b = 0;  // thresholds <= the value: the sample is left of thresholds b..
        while (b < nt && thresholds_[b] <= val[i]) ++b;
        int32_t* bin = bins_.data() + b * kOffsetDims;
        const int32_t* row = row_.data() + i * kOffsetDims;
        for (size_t d = 0; d < kOffsetDims; ++d) bin[d] += row[d];
        ++counts_[b];
      }
      std::array<int64_t, kOffsetDims> left{};
      size_t n_left = 0;
      for (size_t t = 0; t < nt; ++t) {
        const int32_t* bin = bins_.data() + t * kOffsetDims;
        for (size_t d = 0; d < kOffsetDims; ++d) left[d] += bin[d];
        n_left += counts_[t];
        if (t + 1 < nt && thresholds_[t + 1] == thresholds_[t]) continue;
        if (n_left < min_side || m - n_left < min_side) continue;
        const double gain = Score(left.data(), nullptr, n_left) + Score(total.data(), left.data(), m - n_left) - base;
        if (gain > best.gain) best = {features_[f], thresholds_[t], gain};
      }
    }
    return best;
  }

  // Votes of one joint from the leaf's offsets within the vote radius: mean shift
  // from their mean, then again from what is left, up to `modes` times.
  void JointVotes(size_t begin, size_t end, size_t j) {
    pts_.clear();
    const int64_t r2 = int64_t{o_.vote_radius_mm} * o_.vote_radius_mm;
    for (size_t i = begin; i < end; ++i) {
      const int16_t* o = set_.offsets(order_[i]) + 3 * j;
      const IntPoint3 p{o[0], o[1], o[2]};
      if (int64_t{p.x} * p.x + int64_t{p.y} * p.y + int64_t{p.z} * p.z <= r2) pts_.push_back(p);
    }
    const int64_t n = static_cast<int64_t>(end - begin);
    for (int k = 0; k < o_.modes && !pts_.empty(); ++k) {
      IntPoint3 at = Mean(pts_, IntPoint3{}, 0);
      int32_t last = 0;
      for (int32_t r : o_.leaf_windows_mm) {
        if (r <= 0) break;
        at = Mean(pts_, at, r);
        last = r;
      }
      const int64_t lr2 = int64_t{last} * last;
      int64_t members = 0;
      rest_.clear();
      for (const IntPoint3& p : pts_) {
        const int64_t dx = p.x - at.x, dy = p.y - at.y, dz = p.z - at.z;
        if (last == 0 || dx * dx + dy * dy + dz * dz <= lr2)
          ++members;
        else
          rest_.push_back(p);
      }
      if (members == 0) break;
      tree_.votes.push_back({ClampMm(at.x), ClampMm(at.y), ClampMm(at.z), static_cast<uint8_t>(j),
                             static_cast<uint8_t>(std::max<int64_t>(1, RoundingDivide(members * kWeightScale, n)))});
      pts_.swap(rest_);
    }
  }

  // The mean of the points within r of `at` (all for r = 0); `at` if none is.
  static IntPoint3 Mean(const std::vector<IntPoint3>& pts, const IntPoint3& at, int32_t r) {
    const int64_t r2 = int64_t{r} * r;
    int64_t sx = 0, sy = 0, sz = 0, c = 0;
    for (const IntPoint3& p : pts) {
      const int64_t dx = p.x - at.x, dy = p.y - at.y, dz = p.z - at.z;
      if (r > 0 && dx * dx + dy * dy + dz * dz > r2) continue;
      sx += p.x, sy += p.y, sz += p.z, ++c;
    }
    if (c == 0) return at;
    return {static_cast<int32_t>(RoundingDivide(sx, c)), static_cast<int32_t>(RoundingDivide(sy, c)),
            static_cast<int32_t>(RoundingDivide(sz, c))};
  }

  int32_t MakeLeaf(size_t begin, size_t end) {
    const uint32_t leaf = tree_.leaf_count();
    for (size_t j = 0; j < kJointCount; ++j) JointVotes(begin, end, j);
    tree_.leaf_begin.push_back(static_cast<uint32_t>(tree_.votes.size()));
    progress_->Add(end - begin);
    return ~static_cast<int32_t>(leaf);
  }

  const TrainingSet& set_;
  const TrainOptions& o_;
  Rng rng_;
  ProgressShare* progress_;
  Tree tree_;
  std::vector<uint32_t> order_, scratch_, sub_;
  std::vector<int32_t> row_, values_, thresholds_, bins_;
  std::vector<size_t> counts_;
  std::vector<DepthFeature> features_;
  std::vector<IntPoint3> pts_, rest_;
};

}  // namespace

Status CheckTrainOptions(const TrainOptions& o) {
  auto bad = [](const std::string& what) { return Status::InvalidArgument("forest training: " + what); };
  if (o.trees < 1 || o.trees > 64) return bad("trees must be 1..64");
  if (o.max_depth < 0 || o.max_depth > 40) return bad("depth must be 0..40");
  if (o.features < 1 || o.features > 100000) return bad("features must be 1..100000");
  if (o.thresholds < 1 || o.thresholds > 64) return bad("thresholds must be 1..64");
  if (o.min_leaf < 1) return bad("min leaf must be at least 1");
  if (o.split_sample_cap < 2 || o.split_sample_cap > 60000) return bad("split sample cap must be 2..60000");
  if (o.max_offset < 0 || o.max_offset > 10000000) return bad("max offset must be 0..10000000 pixel*mm");
  if (o.modes < 1 || o.modes > static_cast<int>(kMaxModes)) return bad("modes must be 1..4");
  if (o.vote_radius_mm < 1 || o.vote_radius_mm > 30000) return bad("vote radius must be 1..30000 mm");
  if (o.threads < 1 || o.threads > 256) return bad("threads must be 1..256");
  return Status::Ok();
}

size_t TrainingSet::AddFrame(const DepthFrame& frame, const Mask& mask, const Skeleton& truth, int pixels,
                             uint64_t seed) {
  DepthPatch patch(frame, mask);
  if (patch.empty() || pixels <= 0) return 0;
  std::vector<uint32_t> person;  // patch-relative x | y << 16
  for (int y = 0; y < patch.height(); ++y)
    for (int x = 0; x < patch.width(); ++x)
      if (patch.At(x, y) != 0) person.push_back(static_cast<uint32_t>(x) | static_cast<uint32_t>(y) << 16);
  const size_t take = std::min(person.size(), static_cast<size_t>(pixels));
  Rng rng(seed);
  for (size_t i = 0; i < take; ++i) {  // partial Fisher-Yates
    std::swap(person[i], person[i + rng.Below(person.size() - i)]);
  }
  const FixedCamera cam(frame.intrinsics);
  std::array<IntPoint3, kJointCount> joints;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3& q = truth.joints[j].position;
    joints[j] = {static_cast<int32_t>(std::lround(q.x)), static_cast<int32_t>(std::lround(q.y)),
                 static_cast<int32_t>(std::lround(q.z))};
  }
  const uint32_t index = static_cast<uint32_t>(patches_.size());
  for (size_t i = 0; i < take; ++i) {
    const int x = static_cast<int>(person[i] & 0xFFFF), y = static_cast<int>(person[i] >> 16);
    const uint16_t d = patch.At(x, y);
    const int u = x + patch.x0(), v = y + patch.y0();
    samples_.push_back({index, static_cast<uint16_t>(u), static_cast<uint16_t>(v), d, DepthReciprocal(d)});
    const IntPoint3 p = cam.Lift(u, v, d);
    for (const IntPoint3& q : joints) {
      offsets_.push_back(ClampMm(int64_t{q.x} - p.x));
      offsets_.push_back(ClampMm(int64_t{q.y} - p.y));
      offsets_.push_back(ClampMm(int64_t{q.z} - p.z));
    }
  }
  patches_.push_back(std::move(patch));
  return take;
}

Joint MirrorJoint(Joint j) {
  const int i = static_cast<int>(j);
  const int left_arm = static_cast<int>(Joint::kLeftShoulder), right_arm = static_cast<int>(Joint::kRightShoulder);
  const int left_leg = static_cast<int>(Joint::kLeftHip), right_leg = static_cast<int>(Joint::kRightHip);
  if (i >= left_arm && i < right_arm) return static_cast<Joint>(i - left_arm + right_arm);
  if (i >= right_arm && i < left_leg) return static_cast<Joint>(i - right_arm + left_arm);
  if (i >= left_leg && i < right_leg) return static_cast<Joint>(i - left_leg + right_leg);
  if (i >= right_leg) return static_cast<Joint>(i - right_leg + left_leg);
  return j;
}

MirroredFrame MirrorFrame(const DepthFrame& frame, const Mask& mask, const Skeleton& truth) {
  MirroredFrame m;
  m.frame = frame;
  m.mask = mask;
  const int w = frame.width;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < w; ++u) {
      m.frame.at(u, v) = frame.at(w - 1 - u, v);
      m.mask.at(u, v) = mask.at(w - 1 - u, v);
    }
  }
  m.frame.intrinsics.cx = static_cast<double>(w - 1) - frame.intrinsics.cx;
  for (size_t j = 0; j < kJointCount; ++j) {
    JointState s = truth.joints[j];
    s.position.x = -s.position.x;
    s.pixel.u = static_cast<float>(w - 1) - s.pixel.u;
    m.truth[MirrorJoint(static_cast<Joint>(j))] = s;
  }
  return m;
}

size_t TrainingSet::bytes() const {
  size_t b = samples_.size() * sizeof(Sample) + offsets_.size() * sizeof(int16_t);
  for (const DepthPatch& p : patches_) b += p.bytes() + sizeof(DepthPatch);
  return b;
}

Result<Forest> TrainForest(const TrainingSet& set, const TrainOptions& options, const TrainProgress& progress) {
  DEPTHCAP_RETURN_IF_ERROR(CheckTrainOptions(options));
  if (set.size() == 0) return Status::InvalidArgument("forest training: no training pixels");
  Forest forest;
  forest.trees.resize(static_cast<size_t>(options.trees));
  ProgressShare share;
  share.report = &progress;
  share.total = set.size() * forest.trees.size();
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k = next++; k < forest.trees.size(); k = next++) {
      TreeBuilder builder(set, options, SubSeed(options.seed, k), &share);
      forest.trees[k] = builder.Build();
    }
  };
  const size_t threads = std::min(forest.trees.size(), static_cast<size_t>(options.threads));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return forest;
}

}  // namespace depthcap::forest
