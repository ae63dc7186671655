#include "lib/pose/refine.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "lib/pose/point_math.h"

namespace depthcap {
namespace {

using namespace pose_math;

AxisWeights Clamped(const AxisWeights& w) {
  return {std::clamp(w.x, 0.0f, 1.0f), std::clamp(w.y, 0.0f, 1.0f), std::clamp(w.z, 0.0f, 1.0f)};
}

AxisWeights LiveWeight(const JointFusion& f, size_t j, float confidence) {
  if (confidence >= 1.0f) return Clamped(f.measured[j]);
  if (confidence > 0.0f) return Clamped(f.inferred[j]);
  return {};
}

Point3 ScaleAxes(const Point3& a, const AxisWeights& w) { return {a.x * w.x, a.y * w.y, a.z * w.z}; }

}  // namespace

Skeleton AverageSkeletons(const std::vector<Skeleton>& skeletons, const std::vector<float>& weights,
                          const Intrinsics& k) {
  if (skeletons.empty()) return Skeleton{};  // all weights zero: every joint stays default too
  std::vector<JointWeights> per_joint(weights.size());
  for (size_t s = 0; s < weights.size(); ++s) per_joint[s].fill(weights[s]);
  return AverageSkeletonsPerJoint(skeletons, per_joint, k);
}

Skeleton AverageSkeletonsPerJoint(const std::vector<Skeleton>& skeletons, const std::vector<JointWeights>& weights,
                                  const Intrinsics& k) {
  Skeleton out;
  for (size_t j = 0; j < kJointCount; ++j) {
    double total = 0;
    for (const JointWeights& w : weights) total += std::max(0.0f, w[j]);
    if (total <= 0) continue;
    double x = 0, y = 0, z = 0, c = 0;
    for (size_t s = 0; s < skeletons.size(); ++s) {
      const double w = std::max(0.0f, weights[s][j]) / total;
      const JointState& in = skeletons[s].joints[j];
      x += w * in.position.x, y += w * in.position.y, z += w * in.position.z, c += w * in.confidence;
    }
    JointState& o = out.joints[j];
    o.position = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
    o.confidence = static_cast<float>(c);
    Reproject(&o, k);
  }
  return out;
}

Skeleton FuseRootRelative(const Skeleton& retrieved, const Skeleton& live, const JointFusion& fusion,
                          const Intrinsics& k) {
  const size_t root = static_cast<size_t>(Joint::kTorso);
  const Point3 r_root = retrieved.joints[root].position, l_root = live.joints[root].position;
  const AxisWeights w_root = LiveWeight(fusion, root, live.joints[root].confidence);
  const Point3 out_root = Add(r_root, ScaleAxes(Sub(l_root, r_root), w_root));
  Skeleton out = retrieved;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 rel_r = Sub(retrieved.joints[j].position, r_root);
    Point3 rel = rel_r;
    if (j != root) {
      const Point3 gap = Sub(Sub(Sub(live.joints[j].position, l_root), fusion.live_bias[j]), rel_r);
      if (Norm(gap) <= fusion.max_gap_mm)
        rel = Add(rel_r, ScaleAxes(gap, LiveWeight(fusion, j, live.joints[j].confidence)));
    }
    out.joints[j].position = Add(out_root, rel);
    Reproject(&out.joints[j], k);
  }
  return out;
}

std::vector<float> NearnessWeights(const std::vector<uint64_t>& squared_distances, float power) {
  std::vector<float> w(squared_distances.size(), 1.0f);
  if (w.empty() || power <= 0) return w;
  const double d0 = static_cast<double>(*std::min_element(squared_distances.begin(), squared_distances.end())) + 1;
  double sum = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    w[i] = static_cast<float>(std::pow(d0 / (static_cast<double>(squared_distances[i]) + 1), power));
    sum += w[i];
  }
  for (float& x : w) x = static_cast<float>(x * static_cast<double>(w.size()) / sum);
  return w;
}

std::vector<SilhouetteFit> CandidateFits(const SilhouetteEvidence& e, const std::vector<Skeleton>& top, size_t n,
                                         const std::vector<Skeleton>& nearest, size_t m, const SilhouetteParams& params,
                                         const Intrinsics& k) {
  const size_t nt = std::min(n, top.size()), nn = std::min(m, nearest.size());
  std::vector<SilhouetteFit> fits;
  if (e.top_fits != nullptr && e.nearest_fits != nullptr && e.top_fits->size() >= nt && e.nearest_fits->size() >= nn) {
    fits.assign(e.top_fits->begin(), e.top_fits->begin() + static_cast<long>(nt));
    fits.insert(fits.end(), e.nearest_fits->begin(), e.nearest_fits->begin() + static_cast<long>(nn));
  } else if (e.view != nullptr && !e.view->empty()) {
    // A frame can be among the top motions' and the nearest frames both: its fit is
    // computed once (the same skeleton, bit for bit, fits the same).
    std::vector<const Skeleton*> fitted;
    auto fit = [&](const Skeleton& s) {
      for (size_t i = 0; i < fitted.size(); ++i) {
        if (std::memcmp(fitted[i], &s, sizeof s) == 0) return fits[i];
      }
      return FitSilhouette(s, *e.view, k, params);
    };
    for (size_t i = 0; i < nt; ++i) fits.push_back(fit(top[i])), fitted.push_back(&top[i]);
    for (size_t i = 0; i < nn; ++i) fits.push_back(fit(nearest[i])), fitted.push_back(&nearest[i]);
  }
  return fits;
}

PoseCandidates PoolCandidates(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest,
                              const PoseRecipe& recipe, const Intrinsics& k,
                              const std::vector<uint64_t>* nearest_distances, const SilhouetteEvidence& silhouette) {
  const size_t nt = std::min(recipe.top_motions, top.size()), nn = std::min(recipe.nearest_frames, nearest.size());
  PoseCandidates c;
  c.skeletons.assign(top.begin(), top.begin() + static_cast<long>(nt));
  c.skeletons.insert(c.skeletons.end(), nearest.begin(), nearest.begin() + static_cast<long>(nn));
  std::vector<float> weights(c.skeletons.size(), 1.0f);
  if (nearest_distances != nullptr && recipe.nearness_power > 0 && nearest_distances->size() >= nn) {
    const std::vector<uint64_t> d(nearest_distances->begin(), nearest_distances->begin() + static_cast<long>(nn));
    const std::vector<float> w = NearnessWeights(d, recipe.nearness_power);
    std::copy(w.begin(), w.end(), weights.begin() + static_cast<long>(nt));
  }
  c.weights.resize(c.skeletons.size());
  for (size_t i = 0; i < c.skeletons.size(); ++i) c.weights[i].fill(weights[i]);
  if (!recipe.silhouette || c.skeletons.size() < 2) return c;
  const std::vector<SilhouetteFit> fits = CandidateFits(silhouette, top, nt, nearest, nn, recipe.silhouette->params, k);
  if (fits.size() != c.skeletons.size()) return c;
  c.Weigh(SilhouetteWeights(fits, recipe.silhouette->tau_mm));
  return c;
}

void PoseCandidates::Weigh(const std::vector<JointWeights>& w) {
  for (size_t i = 0; i < weights.size(); ++i) {
    for (size_t j = 0; j < kJointCount; ++j) weights[i][j] *= w[i][j];
  }
}

Skeleton AverageCandidates(const PoseCandidates& c, const Intrinsics& k) {
  if (c.skeletons.size() == 1) return c.skeletons[0];
  return AverageSkeletonsPerJoint(c.skeletons, c.weights, k);
}

Skeleton RefinePose(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest, const Skeleton* live,
                    const PoseRecipe& recipe, const Intrinsics& k, const std::vector<uint64_t>* nearest_distances,
                    const SilhouetteEvidence& silhouette) {
  const Skeleton out = AverageCandidates(PoolCandidates(top, nearest, recipe, k, nearest_distances, silhouette), k);
  return recipe.fuse && live != nullptr ? FuseRootRelative(out, *live, recipe.fusion, k) : out;
}

PoseSmoother::PoseSmoother(const PoseRecipe& recipe) {
  alpha_.fill(recipe.smooth_alpha);
  reference_hz_ = recipe.smooth_reference_hz;
  smooths_ = recipe.smooth_alpha < 1.0f;
}

PoseSmoother::PoseSmoother(const std::array<float, kJointCount>& alpha, float reference_hz)
    : alpha_(alpha), reference_hz_(reference_hz) {
  smooths_ = std::any_of(alpha.begin(), alpha.end(), [](float a) { return a < 1.0f; });
}

Skeleton PoseSmoother::Push(const Skeleton& s, const Intrinsics& k, int64_t capture_time_us) {
  float intervals = 1.0f;
  if (has_ && reference_hz_ > 0 && capture_time_us > last_time_us_) {
    const double elapsed_s = static_cast<double>(capture_time_us - last_time_us_) * 1e-6;
    intervals = std::clamp(static_cast<float>(elapsed_s * reference_hz_), 0.1f, 10.0f);
  }
  last_time_us_ = capture_time_us;
  return Blend(s, k, intervals);
}

Skeleton PoseSmoother::Blend(const Skeleton& s, const Intrinsics& k, float intervals) {
  if (!smooths_) return s;
  if (!has_) {
    last_ = s;
    has_ = true;
    return s;
  }
  for (size_t j = 0; j < kJointCount; ++j) {
    JointState& o = last_.joints[j];
    const JointState& in = s.joints[j];
    const float per_frame = std::clamp(alpha_[j], 1e-3f, 1.0f);
    const float a = intervals == 1.0f ? per_frame : 1.0f - std::pow(1.0f - per_frame, intervals);
    o.position = Add(Scale(in.position, a), Scale(o.position, 1.0f - a));
    o.confidence = in.confidence;
    Reproject(&o, k);
  }
  return last_;
}

LiveOffsets::LiveOffsets() : histogram_(kJointCount * 3 * kBins, 0) {}

void LiveOffsets::Add(const Skeleton& live, const Skeleton& reference) {
  const size_t root = static_cast<size_t>(Joint::kTorso);
  if (reference.joints[root].confidence <= 0) return;
  bool any = false;
  for (size_t j = 0; j < kJointCount; ++j) {
    if (j == root || live.joints[j].confidence <= 0 || reference.joints[j].confidence <= 0) continue;
    const Point3 d = Sub(Sub(live.joints[j].position, live.joints[root].position),
                         Sub(reference.joints[j].position, reference.joints[root].position));
    const float axes[3] = {d.x, d.y, d.z};
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) continue;  // a damaged joint
    for (size_t a = 0; a < 3; ++a) {
      sum_[j][a] += axes[a];
      const long mm =
          std::lround(std::clamp(axes[a], -static_cast<float>(kMedianRangeMm), static_cast<float>(kMedianRangeMm)));
      ++histogram_[(j * 3 + a) * kBins + static_cast<size_t>(mm + kMedianRangeMm)];
    }
    ++count_[j];
    any = true;
  }
  if (any) ++pairs_;
}

std::array<Point3, kJointCount> LiveOffsets::Mean() const {
  std::array<Point3, kJointCount> mean{};
  for (size_t j = 0; j < kJointCount; ++j) {
    if (count_[j] == 0) continue;
    const double n = static_cast<double>(count_[j]);
    mean[j] = {static_cast<float>(sum_[j][0] / n), static_cast<float>(sum_[j][1] / n),
               static_cast<float>(sum_[j][2] / n)};
  }
  return mean;
}

float LiveOffsets::Quantile(size_t j, size_t axis, size_t rank) const {
  const uint32_t* bins = histogram_.data() + (j * 3 + axis) * kBins;
  size_t seen = 0, bin = 0;
  while (bin + 1 < kBins && (seen += bins[bin]) < rank) ++bin;
  return static_cast<float>(static_cast<long>(bin) - kMedianRangeMm);
}

std::array<Point3, kJointCount> LiveOffsets::Median() const {
  std::array<Point3, kJointCount> median{};
  for (size_t j = 0; j < kJointCount; ++j) {
    if (count_[j] == 0) continue;
    const size_t half = (count_[j] + 1) / 2;  // the lower median of an even count
    median[j] = {Quantile(j, 0, half), Quantile(j, 1, half), Quantile(j, 2, half)};
  }
  return median;
}

bool DefinesJointsOtherwise(const std::array<Point3, kJointCount>& offsets) {
  for (Joint j :
       {Joint::kHead, Joint::kNeck, Joint::kLeftShoulder, Joint::kRightShoulder, Joint::kLeftHip, Joint::kRightHip}) {
    const Point3 d = offsets[static_cast<size_t>(j)];
    if (d.x * d.x + d.y * d.y + d.z * d.z > kOtherDefinitionMm * kOtherDefinitionMm) return true;
  }
  return false;
}

std::array<Point3, kJointCount> DatabaseLiveBias(const std::array<Point3, kJointCount>& median_offsets) {
  return DefinesJointsOtherwise(median_offsets) ? median_offsets : std::array<Point3, kJointCount>{};
}

PoseRecipe LearnedPoseRecipe() {
  PoseRecipe r;
  r.top_motions = 8;
  r.nearest_frames = 8;
  r.nearness_power = 4.0f;
  r.fuse = true;
  r.fusion.max_gap_mm = 400;
  r.fusion.measured = {{{0.6f, 0.6f, 0.4f},
                        {0.0f, 0.2f, 0.2f},
                        {0.2f, 0.5f, 1.0f},
                        {0.2f, 0.2f, 0.1f},
                        {0.2f, 0.0f, 0.3f},
                        {0.8f, 0.3f, 0.9f},
                        {0.1f, 0.1f, 0.1f},
                        {0.2f, 0.2f, 0.4f},
                        {0.6f, 0.2f, 0.6f},
                        {0.6f, 0.0f, 0.1f},
                        {0.2f, 0.0f, 0.5f},
                        {0.5f, 0.0f, 0.8f},
                        {1.0f, 0.0f, 0.3f},
                        {0.2f, 0.0f, 0.0f},
                        {0.3f, 0.0f, 0.7f}}};
  r.fusion.inferred = {{{0.0f, 0.0f, 0.0f},
                        {0.0f, 0.0f, 0.0f},
                        {0.0f, 0.0f, 0.0f},
                        {0.0f, 0.0f, 0.0f},
                        {0.3f, 0.7f, 0.2f},
                        {0.2f, 1.0f, 0.6f},
                        {0.0f, 0.0f, 0.0f},
                        {0.3f, 0.2f, 0.3f},
                        {0.2f, 0.2f, 0.3f},
                        {0.0f, 0.0f, 0.0f},
                        {0.7f, 0.2f, 0.9f},
                        {0.0f, 0.0f, 0.9f},
                        {0.0f, 0.0f, 0.0f},
                        {0.6f, 0.2f, 0.8f},
                        {0.0f, 0.0f, 0.8f}}};
  r.fusion.live_bias = {{{24, -37, -3},
                         {42, 99, 36},
                         {0, 0, 0},
                         {73, 81, -34},
                         {50, 82, -13},
                         {-40, 135, 51},
                         {-22, 71, -11},
                         {-16, 86, 0},
                         {56, 85, 67},
                         {61, -80, -42},
                         {3, 15, 1},
                         {2, 5, 89},
                         {-33, -83, -7},
                         {22, 14, 4},
                         {63, -4, 101}}};
  r.smooth_alpha = 0.7f;
  r.silhouette = SilhouetteWeighting{25.0f, {}};
  return r;
}

PoseRecipe JointModelPoseRecipe() {
  PoseRecipe r;
  r.top_motions = 8;
  r.nearest_frames = 8;
  r.nearness_power = 2.0f;
  r.fuse = true;
  r.fusion.max_gap_mm = 250;
  // The estimator gives every joint it places confidence 1: only `measured` weighs,
  // and the live skeleton is fused without a bias (`inferred`, `live_bias` stay 0).
  r.fusion.measured = {{{1.0f, 0.9f, 0.9f},
                        {0.4f, 0.7f, 0.5f},
                        {0.9f, 0.8f, 1.0f},
                        {0.9f, 0.5f, 0.8f},
                        {1.0f, 0.8f, 1.0f},
                        {0.6f, 0.8f, 0.8f},
                        {0.8f, 0.3f, 0.5f},
                        {0.8f, 0.4f, 0.7f},
                        {0.6f, 0.5f, 0.7f},
                        {1.0f, 0.3f, 0.3f},
                        {1.0f, 0.2f, 1.0f},
                        {0.7f, 0.0f, 1.0f},
                        {1.0f, 0.1f, 0.4f},
                        {1.0f, 0.1f, 1.0f},
                        {0.5f, 0.0f, 1.0f}}};
  r.smooth_alpha = 0.7f;
  r.silhouette = SilhouetteWeighting{25.0f, {}};
  return r;
}

}  // namespace depthcap
