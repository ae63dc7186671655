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

float LiveWeight(const JointFusion& f, size_t j, float confidence) {
  if (confidence >= 1.0f) return std::clamp(f.measured[j], 0.0f, 1.0f);
  if (confidence > 0.0f) return std::clamp(f.inferred[j], 0.0f, 1.0f);
  return 0.0f;
}

}  // namespace

Skeleton AverageSkeletons(const std::vector<Skeleton>& skeletons, const std::vector<float>& weights,
                          const Intrinsics& k) {
  Skeleton out;
  double total = 0;
  for (float w : weights) total += std::max(0.0f, w);
  if (skeletons.empty() || total <= 0) return out;
  for (size_t j = 0; j < kJointCount; ++j) {
    double x = 0, y = 0, z = 0, c = 0;
    for (size_t s = 0; s < skeletons.size(); ++s) {
      const double w = std::max(0.0f, weights[s]) / total;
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
  const float w_root = LiveWeight(fusion, root, live.joints[root].confidence);
  const Point3 out_root = Add(r_root, Scale(Sub(l_root, r_root), w_root));
  Skeleton out = retrieved;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 rel_r = Sub(retrieved.joints[j].position, r_root);
    Point3 rel = rel_r;
    if (j != root) {
      const Point3 gap = Sub(Sub(Sub(live.joints[j].position, l_root), fusion.live_bias[j]), rel_r);
      float w = LiveWeight(fusion, j, live.joints[j].confidence);
      if (Norm(gap) > fusion.max_gap_mm) w = 0;
      rel = Add(rel_r, Scale(gap, w));
    }
    out.joints[j].position = Add(out_root, rel);
    Reproject(&out.joints[j], k);
  }
  return out;
}

Skeleton PoseSmoother::Push(const Skeleton& s, const Intrinsics& k) {
  const float a = std::clamp(alpha_, 1e-3f, 1.0f);
  if (!has_) {
    last_ = s;
    has_ = true;
    return s;
  }
  for (size_t j = 0; j < kJointCount; ++j) {
    JointState& o = last_.joints[j];
    const JointState& in = s.joints[j];
    o.position = Add(Scale(in.position, a), Scale(o.position, 1.0f - a));
    o.confidence = in.confidence;
    Reproject(&o, k);
  }
  return last_;
}

Skeleton RefinePose(const std::vector<Skeleton>& top, const std::vector<Skeleton>& nearest, const Skeleton* live,
                    const PoseRecipe& recipe, const Intrinsics& k) {
  const size_t n = std::min(recipe.top_motions, top.size()), m = std::min(recipe.nearest_frames, nearest.size());
  Skeleton out;
  if (n == 1 && m == 0) {
    out = top[0];
  } else {
    std::vector<Skeleton> pool(top.begin(), top.begin() + static_cast<long>(n));
    pool.insert(pool.end(), nearest.begin(), nearest.begin() + static_cast<long>(m));
    out = AverageSkeletons(pool, std::vector<float>(pool.size(), 1.0f), k);
  }
  if (recipe.fuse && live != nullptr) out = FuseRootRelative(out, *live, recipe.fusion, k);
  return out;
}

PoseRecipe LearnedPoseRecipe() {
  PoseRecipe r;
  // depthcap eval (MSR Action3D, train s01 s03 s05 s07 by leaving one subject out;
  // features MatchingFeatureSpec(); printed in its report). Joint order: skeleton.h.
  r.top_motions = 5;
  r.nearest_frames = 8;
  r.fuse = true;
  r.fusion.max_gap_mm = 300;
  r.fusion.measured = {0.6f, 0.1f, 0.5f, 0.2f, 0.2f, 0.4f, 0.1f, 0.3f, 0.3f, 0.3f, 0.0f, 0.3f, 0.5f, 0.1f, 0.2f};
  r.fusion.inferred = {0.0f, 0.0f, 0.0f, 0.0f, 0.4f, 0.7f, 0.0f, 0.3f, 0.1f, 0.0f, 0.7f, 0.1f, 0.0f, 0.5f, 0.0f};
  r.fusion.live_bias = {{{24, -37, -3}, {42, 99, 36}, {0, 0, 0}, {73, 81, -34}, {50, 82, -13},
                         {-40, 135, 52}, {-22, 71, -11}, {2, 53, 37}, {92, 18, 138}, {61, -80, -42},
                         {2, 15, 1}, {2, 5, 89}, {-33, -83, -7}, {22, 14, 4}, {63, -4, 101}}};
  r.smooth_alpha = 0.7f;
  return r;
}

}  // namespace depthcap
