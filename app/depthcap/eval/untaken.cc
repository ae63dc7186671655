#include "app/depthcap/eval/untaken.h"

#include <algorithm>
#include <cmath>

#include "lib/pose/point_math.h"
#include "lib/pose/refine.h"

namespace depthcap::app {
namespace {

using namespace pose_math;

// The median of `v` (reordered); the mean of the middle two for an even count.
float Median(std::vector<float>* v) {
  std::sort(v->begin(), v->end());
  const size_t n = v->size();
  return n % 2 ? (*v)[n / 2] : 0.5f * ((*v)[n / 2 - 1] + (*v)[n / 2]);
}

}  // namespace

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

BodyPart PartOf(Joint j) {
  switch (j) {
    case Joint::kLeftElbow:
    case Joint::kLeftHand: return BodyPart::kLeftArm;
    case Joint::kRightElbow:
    case Joint::kRightHand: return BodyPart::kRightArm;
    case Joint::kLeftKnee:
    case Joint::kLeftFoot: return BodyPart::kLeftLeg;
    case Joint::kRightKnee:
    case Joint::kRightFoot: return BodyPart::kRightLeg;
    default: return BodyPart::kTrunk;
  }
}

PartCosts PartSilhouetteCosts(const Skeleton& s, const SilhouetteFit& fit, const PersonView& view, const Intrinsics& k,
                              const SilhouetteParams& params) {
  PartCosts out{};
  if (view.empty() || k.fx <= 0) return out;
  std::array<double, kBodyPartCount> sum{};
  std::array<int, kBodyPartCount> n{};
  for (const SilhouettePoint& p : SilhouettePoints(s, params)) {
    const BodyPart outer = PartOf(p.to);
    const size_t i = static_cast<size_t>(outer == BodyPart::kTrunk ? PartOf(p.from) : outer);
    sum[i] += SilhouettePointCost(p.position, view, k, params), ++n[i];
  }
  for (size_t i = 0; i < kBodyPartCount; ++i) out[i] = (n[i] ? static_cast<float>(sum[i] / n[i]) : 0.0f) + fit.cover;
  return out;
}

std::vector<JointWeights> PartSilhouetteWeights(const std::vector<PartCosts>& costs, float tau_mm) {
  JointWeights ones{};
  ones.fill(1.0f);
  std::vector<JointWeights> w(costs.size(), ones);
  if (tau_mm <= 0 || costs.empty()) return w;
  for (size_t j = 0; j < kJointCount; ++j) {
    const size_t part = static_cast<size_t>(PartOf(static_cast<Joint>(j)));
    float best = costs[0][part];
    for (const PartCosts& c : costs) best = std::min(best, c[part]);
    for (size_t i = 0; i < costs.size(); ++i) w[i][j] = std::exp(-(costs[i][part] - best) / tau_mm);
  }
  return w;
}

}  // namespace depthcap::app
