// Point arithmetic of the pose code: positions in mm, camera frame (depth_frame.h).
// For .cc files; headers keep to their own contracts.
// Thread-safety: pure functions.
#pragma once
#include <cmath>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"

namespace depthcap::pose_math {

inline Point3 Sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Point3 Add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Point3 Scale(const Point3& a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float Norm(const Point3& a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// |a - b| summed in double precision (errors over many frames).
inline double Distance(const Point3& a, const Point3& b) {
  const Point3 d = Sub(a, b);
  return std::sqrt(static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y + static_cast<double>(d.z) * d.z);
}

// The joint's pixel re-projected with k (joints at z <= 0 keep theirs).
inline void Reproject(JointState* j, const Intrinsics& k) {
  if (j->position.z > 0) j->pixel = Project(k, j->position);
}

// static_cast<int>(std::lround(f)) (halves away from zero) without the library call
// for |f| < 2^30: the fraction f - trunc(f) is exact in float.
inline int RoundToInt(float f) {
  if (!(std::fabs(f) < 1073741824.0f)) return static_cast<int>(std::lround(f));
  const int t = static_cast<int>(f);
  const float fraction = f - static_cast<float>(t);
  return fraction >= 0.5f ? t + 1 : fraction <= -0.5f ? t - 1 : t;
}

}  // namespace depthcap::pose_math
