#include "lib/pose/refine.h"

#include <algorithm>
#include <cmath>

namespace depthcap {
namespace {

void Reproject(JointState* j, const Intrinsics& k) {
  if (j->position.z > 0) j->pixel = Project(k, j->position);
}

Point3 Sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 Add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 Scale(const Point3& a, float s) { return {a.x * s, a.y * s, a.z * s}; }
float Norm(const Point3& a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

AxisWeights Clamped(const AxisWeights& w) {
  return {std::clamp(w.x, 0.0f, 1.0f), std::clamp(w.y, 0.0f, 1.0f), std::clamp(w.z, 0.0f, 1.0f)};
}

AxisWeights LiveWeight(const JointFusion& f, size_t j, float confidence) {
  if (confidence >= 1.0f) return Clamped(f.measured[j]);
  if (confidence > 0.0f) return Clamped(f.inferred[j]);
  return {};
}

Point3 ScaleAxes(const Point3& a, const AxisWeights& w) { return {a.x * w.x, a.y * w.y, a.z * w.z}; }

// The median of `v` (reordered); the mean of the middle two for an even count.
float Median(std::vector<float>* v) {
  std::sort(v->begin(), v->end());
  const size_t n = v->size();
  return n % 2 ? (*v)[n / 2] : 0.5f * ((*v)[n / 2 - 1] + (*v)[n / 2]);
}

// The first n of `top` and the first m of `nearest` (fewer where they hold fewer).
std::vector<Skeleton> Pool(const std::vector<Skeleton>& top, size_t n, const std::vector<Skeleton>& nearest, size_t m) {
  std::vector<Skeleton> pool(top.begin(), top.begin() + static_cast<long>(std::min(n, top.size())));
  pool.insert(pool.end(), nearest.begin(), nearest.begin() + static_cast<long>(std::min(m, nearest.size())));
  return pool;
}

// The silhouette fits of Pool(top, n, nearest, m): given, or computed from the view;
// empty when there is neither.
std::vector<SilhouetteFit> PoolFits(const SilhouetteEvidence& e, const std::vector<Skeleton>& top, size_t n,
                                    const std::vector<Skeleton>& nearest, size_t m, const PoseRecipe& recipe,
                                    const Intrinsics& k) {
  const size_t nt = std::min(n, top.size()), nn = std::min(m, nearest.size());
  std::vector<SilhouetteFit> fits;
  if (e.top_fits != nullptr && e.nearest_fits != nullptr && e.top_fits->size() >= nt && e.nearest_fits->size() >= nn) {
    fits.assign(e.top_fits->begin(), e.top_fits->begin() + static_cast<long>(nt));
    fits.insert(fits.end(), e.nearest_fits->begin(), e.nearest_fits->begin() + static_cast<long>(nn));
  } else if (e.view != nullptr && !e.view->empty()) {
    for (size_t i = 0; i < nt; ++i) fits.push_back(FitSilhouette(top[i], *e.view, k, recipe.silhouette));
    for (size_t i = 0; i < nn; ++i) fits.push_back(FitSilhouette(nearest[i], *e.view, k, recipe.silhouette));
  }
  return fits;
}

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

Skeleton RobustAverageSkeletons(const std::vector<Skeleton>& skeletons, float keep_share, const Intrinsics& k) {
  Skeleton out = AverageSkeletons(skeletons, std::vector<float>(skeletons.size(), 1.0f), k);
  const size_t n = skeletons.size();
  if (n == 0) return out;
  const float share = std::clamp(keep_share, 1e-6f, 1.0f);
  const size_t keep = std::clamp<size_t>(static_cast<size_t>(std::ceil(share * static_cast<float>(n) - 1e-4f)), 1, n);
  const size_t root = static_cast<size_t>(Joint::kTorso);
  const Point3 out_root = out.joints[root].position;
  std::vector<Point3> rel(n);
  std::vector<float> xs(n), ys(n), zs(n);
  std::vector<size_t> order(n);
  for (size_t j = 0; j < kJointCount; ++j) {
    if (j == root) continue;
    for (size_t s = 0; s < n; ++s) {
      rel[s] = Sub(skeletons[s].joints[j].position, skeletons[s].joints[root].position);
      xs[s] = rel[s].x, ys[s] = rel[s].y, zs[s] = rel[s].z;
    }
    const Point3 median{Median(&xs), Median(&ys), Median(&zs)};
    for (size_t s = 0; s < n; ++s) order[s] = s;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return Norm(Sub(rel[a], median)) < Norm(Sub(rel[b], median)); });
    Point3 sum{};
    for (size_t i = 0; i < keep; ++i) sum = Add(sum, rel[order[i]]);
    out.joints[j].position = Add(out_root, Scale(sum, 1.0f / static_cast<float>(keep)));
    Reproject(&out.joints[j], k);
  }
  return out;
}

Skeleton CalibrateRootRelative(const Skeleton& s, const PoseCalibration& c, const Intrinsics& k) {
  const size_t root = static_cast<size_t>(Joint::kTorso);
  const Point3 r = s.joints[root].position;
  Skeleton out = s;
  for (size_t j = 0; j < kJointCount; ++j) {
    if (j == root) continue;
    out.joints[j].position = Add(r, Add(Scale(Sub(s.joints[j].position, r), c.scale[j]), c.offset[j]));
    Reproject(&out.joints[j], k);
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
      if (Norm(gap) <= fusion.max_gap_mm) rel = Add(rel_r, ScaleAxes(gap, LiveWeight(fusion, j, live.joints[j].confidence)));
    }
    out.joints[j].position = Add(out_root, rel);
    Reproject(&out.joints[j], k);
  }
  return out;
}

Skeleton DifferentialLive(const Skeleton& average, const Skeleton& live, const Skeleton& candidates_live,
                          const Intrinsics& k) {
  const size_t root = static_cast<size_t>(Joint::kTorso);
  const Point3 a_root = average.joints[root].position, l_root = live.joints[root].position;
  const Point3 c_root = candidates_live.joints[root].position;
  const Point3 out_root = Add(a_root, Sub(l_root, c_root));
  Skeleton out = average;
  for (size_t j = 0; j < kJointCount; ++j) {
    JointState& o = out.joints[j];
    const Point3 seen = Sub(live.joints[j].position, l_root), usual = Sub(candidates_live.joints[j].position, c_root);
    o.position = j == root ? out_root : Add(Add(out_root, Sub(average.joints[j].position, a_root)), Sub(seen, usual));
    const bool both = live.joints[j].confidence > 0 && candidates_live.joints[j].confidence > 0;
    o.confidence = both ? live.joints[j].confidence : 0.0f;
    Reproject(&o, k);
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

float PoseSpread(const std::vector<Skeleton>& skeletons) {
  const size_t n = skeletons.size(), root = static_cast<size_t>(Joint::kTorso);
  if (n < 2) return 0;
  double total = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    if (j == root) continue;
    Point3 mean{};
    for (const Skeleton& s : skeletons) mean = Add(mean, Sub(s.joints[j].position, s.joints[root].position));
    mean = Scale(mean, 1.0f / static_cast<float>(n));
    for (const Skeleton& s : skeletons) total += Norm(Sub(Sub(s.joints[j].position, s.joints[root].position), mean));
  }
  return static_cast<float>(total / static_cast<double>(n * (kJointCount - 1)));
}

PoseSmoother::PoseSmoother(float alpha, float extremity_alpha) {
  alpha_.fill(alpha);
  if (extremity_alpha <= 0) return;
  for (Joint j : {Joint::kLeftHand, Joint::kRightHand, Joint::kLeftFoot, Joint::kRightFoot}) {
    alpha_[static_cast<size_t>(j)] = extremity_alpha;
  }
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

Skeleton RefinePose(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest, const Skeleton* live,
                    const PoseRecipe& recipe, const Intrinsics& k, const std::vector<uint64_t>* nearest_distances,
                    const SilhouetteEvidence& silhouette) {
  size_t n = recipe.top_motions, m = recipe.nearest_frames;
  std::vector<Skeleton> pool = Pool(top, n, nearest, m);
  if (recipe.widen_above_mm > 0 && PoseSpread(pool) > recipe.widen_above_mm) {
    n = recipe.wide_top_motions, m = recipe.wide_nearest_frames;
    pool = Pool(top, n, nearest, m);
  }
  std::vector<float> weights(pool.size(), 1.0f);
  const size_t first_near = std::min(n, top.size());
  if (nearest_distances != nullptr && recipe.nearness_power > 0 && nearest_distances->size() >= pool.size() - first_near) {
    const std::vector<uint64_t> d(nearest_distances->begin(),
                                  nearest_distances->begin() + static_cast<long>(pool.size() - first_near));
    const std::vector<float> w = NearnessWeights(d, recipe.nearness_power);
    std::copy(w.begin(), w.end(), weights.begin() + static_cast<long>(first_near));
  }
  Skeleton out;
  if (pool.size() == 1) {
    out = pool[0];
  } else if (!pool.empty() && recipe.keep_share < 1.0f) {
    out = RobustAverageSkeletons(pool, recipe.keep_share, k);
  } else if (!pool.empty()) {
    const std::vector<SilhouetteFit> fits = recipe.silhouette_tau_mm > 0
                                                ? PoolFits(silhouette, top, n, nearest, m, recipe, k)
                                                : std::vector<SilhouetteFit>{};
    // The candidates' weights, per joint times their silhouette weights when there are fits.
    std::vector<JointWeights> per_joint(pool.size());
    for (size_t i = 0; i < pool.size(); ++i) per_joint[i].fill(weights[i]);
    if (fits.size() == pool.size()) {
      const std::vector<JointWeights> fit = SilhouetteWeights(fits, recipe.silhouette_tau_mm, recipe.silhouette_per_part);
      for (size_t i = 0; i < pool.size(); ++i) {
        for (size_t j = 0; j < kJointCount; ++j) per_joint[i][j] *= fit[i][j];
      }
    }
    out = AverageSkeletonsPerJoint(pool, per_joint, k);
  }
  if (recipe.calibrate && !pool.empty()) out = CalibrateRootRelative(out, recipe.calibration, k);
  if (recipe.fuse && live != nullptr) out = FuseRootRelative(out, *live, recipe.fusion, k);
  return out;
}

PoseRecipe LearnedPoseRecipe() {
  PoseRecipe r;
  // depthcap eval (MSR Action3D, train s01 s03 s05 s07 by leaving one subject out;
  // features MatchingFeatureSpec(); printed in its report). Joint order: skeleton.h.
  // Re-chosen after lib/segment's flat-face rule changed the masks (eval cache
  // version 2): top-8 motions instead of 5 (LOSO 112.0 mm either way, top-8 lower).
  // The nearest frames weighted by feature distance, power 4 (LOSO 111.7 mm, p 83.5%
  // against 112.0 / 83.1), and the fusion re-learned on that mean. The robust
  // average, widening, calibration and hands/feet smoothing were not taken
  // (docs/accuracy.md). Pass the matcher's FrameHits::nearest_distances to RefinePose.
  // Re-chosen with the side/top projection terms in the features (eval cache version
  // 4): top-5 motions (LOSO 107.7 mm against 108.0 for top-8), fusion re-learned.
  // The candidates weighted by their agreement with the live silhouette and depth
  // (silhouette.h, tau 25 mm; eval cache version 5): LOSO 105.9 mm, p 86.2% against
  // 107.2 / 85.5 before the fusion; fusion re-learned. Pass the live person's view.
  // lib/skeleton's hands in front of the body (eval cache version 6), the knee / foot /
  // head feature terms at body_weight 0.25 (features.h; LOSO 95.6 mm against 96.8 at
  // 0.5), the top-8 motions, the fusion weights learned per camera axis (taken on train
  // figures cross-fitted by subject: 102.5 mm, p 86.9% against 104.3 / 86.5), tau 25.
  r.top_motions = 8;
  r.nearest_frames = 8;
  r.nearness_power = 4.0f;
  r.fuse = true;
  r.fusion.max_gap_mm = 400;
  r.fusion.measured = {{{0.6f, 0.6f, 0.4f}, {0.0f, 0.2f, 0.2f}, {0.2f, 0.5f, 1.0f}, {0.2f, 0.2f, 0.1f},
                        {0.2f, 0.0f, 0.3f}, {0.8f, 0.3f, 0.9f}, {0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.4f},
                        {0.6f, 0.2f, 0.6f}, {0.6f, 0.0f, 0.1f}, {0.2f, 0.0f, 0.5f}, {0.5f, 0.0f, 0.8f},
                        {1.0f, 0.0f, 0.3f}, {0.2f, 0.0f, 0.0f}, {0.3f, 0.0f, 0.7f}}};
  r.fusion.inferred = {{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f},
                        {0.3f, 0.7f, 0.2f}, {0.2f, 1.0f, 0.6f}, {0.0f, 0.0f, 0.0f}, {0.3f, 0.2f, 0.3f},
                        {0.2f, 0.2f, 0.3f}, {0.0f, 0.0f, 0.0f}, {0.7f, 0.2f, 0.9f}, {0.0f, 0.0f, 0.9f},
                        {0.0f, 0.0f, 0.0f}, {0.6f, 0.2f, 0.8f}, {0.0f, 0.0f, 0.8f}}};
  r.fusion.live_bias = {{{24, -37, -3}, {42, 99, 36}, {0, 0, 0}, {73, 81, -34}, {50, 82, -13},
                         {-40, 135, 51}, {-22, 71, -11}, {-16, 86, 0}, {56, 85, 67}, {61, -80, -42},
                         {3, 15, 1}, {2, 5, 89}, {-33, -83, -7}, {22, 14, 4}, {63, -4, 101}}};
  r.smooth_alpha = 0.7f;
  r.silhouette_tau_mm = 25.0f;
  return r;
}

}  // namespace depthcap
