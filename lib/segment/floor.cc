#include "lib/segment/floor.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace depthcap {
namespace {

constexpr double kPi = 3.14159265358979323846;

// xorshift32: a tiny deterministic generator, the same sequence on every platform.
class XorShift32 {
 public:
  explicit XorShift32(uint32_t seed) : state_(seed == 0 ? 1u : seed) {}
  uint32_t Next() {
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }
  size_t Below(size_t n) { return static_cast<size_t>(Next() % static_cast<uint32_t>(n)); }

 private:
  uint32_t state_;
};

std::vector<Point3> SampleLowerImage(const DepthFrame& frame, const FloorSearchOptions& o) {
  const int step = o.grid_step_px > 0 ? o.grid_step_px : std::max(1, frame.width / 80);
  const int first_row = static_cast<int>(frame.height * (1.0 - o.lower_fraction));
  std::vector<Point3> points;
  for (int v = std::max(0, first_row); v < frame.height; v += step) {
    for (int u = 0; u < frame.width; u += step) {
      const uint16_t z = frame.at(u, v);
      if (z == 0) continue;
      points.push_back(Unproject(frame.intrinsics, static_cast<float>(u), static_cast<float>(v), z));
    }
  }
  return points;
}

// The plane through three points with its normal pointing up; invalid when the points
// are (nearly) collinear.
FloorPlane PlaneThrough(const Point3& a, const Point3& b, const Point3& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
  FloorPlane p;
  if (len < 1e-6) return p;
  const double sign = ny < 0 ? -1.0 : 1.0;
  nx *= sign / len, ny *= sign / len, nz *= sign / len;
  p.normal = {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)};
  p.offset_mm = static_cast<float>(-(nx * a.x + ny * a.y + nz * a.z));
  p.valid = true;
  return p;
}

size_t CountInliers(const std::vector<Point3>& pts, const FloorPlane& plane, double tol) {
  size_t n = 0;
  for (const Point3& p : pts) n += std::fabs(plane.HeightMm(p)) <= tol;
  return n;
}

// Least-squares plane (smallest principal axis) of the inliers of `plane`.
FloorPlane Refine(const std::vector<Point3>& pts, const FloorPlane& plane, double tol) {
  cv::Vec3d mean(0, 0, 0);
  std::vector<cv::Vec3d> in;
  for (const Point3& p : pts) {
    if (std::fabs(plane.HeightMm(p)) > tol) continue;
    in.emplace_back(p.x, p.y, p.z);
    mean += in.back();
  }
  if (in.size() < 3) return plane;
  mean *= 1.0 / static_cast<double>(in.size());
  cv::Matx33d cov = cv::Matx33d::zeros();
  for (const cv::Vec3d& q : in) {
    const cv::Vec3d d = q - mean;
    cov += d * d.t();
  }
  cv::Matx31d values;
  cv::Matx33d vectors;
  cv::eigen(cov, values, vectors);
  cv::Vec3d n(vectors(2, 0), vectors(2, 1), vectors(2, 2));
  if (n[1] < 0) n = -n;
  FloorPlane r;
  r.normal = {static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2])};
  r.offset_mm = static_cast<float>(-n.dot(mean));
  r.valid = true;
  return r;
}

// Whether the inliers span enough floor to be one (legs and feet do not).
bool SpansFloor(const std::vector<Point3>& pts, const FloorPlane& plane, const FloorSearchOptions& o) {
  float min_x = 1e9f, max_x = -1e9f, min_z = 1e9f, max_z = -1e9f;
  size_t n = 0;
  for (const Point3& p : pts) {
    if (std::fabs(plane.HeightMm(p)) > o.inlier_mm) continue;
    ++n;
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_z = std::min(min_z, p.z), max_z = std::max(max_z, p.z);
  }
  const double needed = o.min_inlier_share * static_cast<double>(pts.size());
  return static_cast<double>(n) >= std::max(needed, 3.0) && max_x - min_x >= o.min_width_mm &&
         max_z - min_z >= o.min_depth_span_mm;
}

}  // namespace

FloorPlane FindFloorPlane(const DepthFrame& frame, const FloorSearchOptions& o) {
  const std::vector<Point3> pts = SampleLowerImage(frame, o);
  FloorPlane best;
  if (pts.size() < 3) return best;
  const double min_up = std::cos(o.max_tilt_deg * kPi / 180.0);
  XorShift32 rng(o.seed);
  size_t best_count = 0;
  for (int it = 0; it < o.iterations; ++it) {
    const FloorPlane h = PlaneThrough(pts[rng.Below(pts.size())], pts[rng.Below(pts.size())],
                                      pts[rng.Below(pts.size())]);
    if (!h.valid || h.normal.y < min_up) continue;
    const size_t count = CountInliers(pts, h, o.inlier_mm);
    if (count > best_count) best_count = count, best = h;
  }
  if (!best.valid) return best;
  FloorPlane refined = Refine(pts, best, o.inlier_mm);
  if (refined.normal.y < min_up) refined = best;
  if (!SpansFloor(pts, refined, o)) return FloorPlane{};
  return refined;
}

}  // namespace depthcap
