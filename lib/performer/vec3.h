// Vec3: the double-precision 3-vector the performer's geometry is done in (mm).
#pragma once

#include <cmath>

#include "lib/core/depth_frame.h"

namespace depthcap {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 Cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double Length(Vec3 a) { return std::sqrt(Dot(a, a)); }
inline Vec3 Normalized(Vec3 a) {
  const double n = Length(a);
  return n > 0 ? a * (1.0 / n) : Vec3{};
}
inline Vec3 ToVec3(const Point3& p) { return {p.x, p.y, p.z}; }
inline Point3 ToPoint3(Vec3 v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

inline double Radians(double deg) { return deg * (3.14159265358979323846 / 180.0); }

}  // namespace depthcap
