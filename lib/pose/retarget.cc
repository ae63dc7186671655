#include "lib/pose/retarget.h"

#include <algorithm>
#include <cmath>

namespace depthcap {
namespace {

void Reproject(JointState* j, const Intrinsics& k) {
  if (j->position.z > 0) j->pixel = Project(k, j->position);
}

}  // namespace

PersonAnchor AnchorOf(const StoredPersonStats& stats, double fy) {
  PersonAnchor a;
  a.centroid_mm = stats.centroid_mm;
  if (fy > 0 && stats.median_depth_mm > 0) {
    a.height_mm = static_cast<float>((stats.max_v - stats.min_v + 1) * static_cast<double>(stats.median_depth_mm) / fy);
  }
  return a;
}

Skeleton Retarget(const Skeleton& matched, const PersonAnchor& from, const PersonAnchor& to, const Intrinsics& k,
                  const RetargetParams& params) {
  float s = 1.0f;
  if (from.height_mm > 0 && to.height_mm > 0)
    s = std::clamp(to.height_mm / from.height_mm, params.min_scale, params.max_scale);
  Skeleton out = matched;
  for (JointState& j : out.joints) {
    j.position.x = to.centroid_mm.x + s * (j.position.x - from.centroid_mm.x);
    j.position.y = to.centroid_mm.y + s * (j.position.y - from.centroid_mm.y);
    j.position.z = to.centroid_mm.z + s * (j.position.z - from.centroid_mm.z);
    Reproject(&j, k);
  }
  return out;
}

Skeleton Fuse(const Skeleton& retrieved, const Skeleton& live, const Intrinsics& k, const FuseParams& params) {
  Skeleton out = retrieved;
  if (params.live_weight <= 0) return out;
  const float w = std::min(params.live_weight, 1.0f);
  for (size_t i = 0; i < kJointCount; ++i) {
    const JointState& l = live.joints[i];
    JointState& r = out.joints[i];
    if (l.confidence < 1.0f) continue;
    const float dx = l.position.x - r.position.x, dy = l.position.y - r.position.y, dz = l.position.z - r.position.z;
    if (std::sqrt(dx * dx + dy * dy + dz * dz) > params.max_gap_mm) continue;
    r.position = {r.position.x + w * dx, r.position.y + w * dy, r.position.z + w * dz};
    Reproject(&r, k);
  }
  return out;
}

}  // namespace depthcap
