#include "lib/segment/floor.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace depthcap {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Pairs come from a flat neighbourhood (the floor is a wide, shallow band in the
// image): up to 16 grid cells apart across, 1 to 6 rows apart.
constexpr int kNeighbourhoodU = 16;
constexpr int kNeighbourhoodV = 6;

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

// The sampled points of the lower image, with their grid cells (floor triplets are
// drawn from one neighbourhood, so a floor covering a fifth of the samples is still
// hit by most hypotheses).
struct Samples {
  std::vector<Point3> points;
  std::vector<int> cell_u, cell_v;
  std::vector<float> row;  // image row v, pixels
};

Samples SampleLowerImage(const DepthFrame& frame, const FloorSearchOptions& o) {
  const int step = o.grid_step_px > 0 ? o.grid_step_px : std::max(1, frame.width / 160);
  const int first_row = static_cast<int>(frame.height * (1.0 - o.lower_fraction));
  Samples s;
  const size_t most = static_cast<size_t>((frame.height - std::max(0, first_row) + step - 1) / step) *
                      static_cast<size_t>((frame.width + step - 1) / step);  // the grid's positions
  s.points.reserve(most), s.cell_u.reserve(most), s.cell_v.reserve(most), s.row.reserve(most);
  for (int v = std::max(0, first_row); v < frame.height; v += step) {
    for (int u = 0; u < frame.width; u += step) {
      const uint16_t z = frame.at(u, v);
      if (z == 0) continue;
      s.points.push_back(Unproject(frame.intrinsics, static_cast<float>(u), static_cast<float>(v), z));
      s.cell_u.push_back(u / step), s.cell_v.push_back(v / step);
      s.row.push_back(static_cast<float>(v));
    }
  }
  return s;
}

// A random sample in the neighbourhood of sample `first` (tries a few times).
size_t NearbySample(const Samples& s, size_t first, XorShift32& rng) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    const size_t j = rng.Below(s.points.size());
    const int dv = std::abs(s.cell_v[j] - s.cell_v[first]);
    if (std::abs(s.cell_u[j] - s.cell_u[first]) <= kNeighbourhoodU && dv >= 1 && dv <= kNeighbourhoodV) return j;
  }
  return first;  // none found: the caller skips the hypothesis
}

// The roll-free plane through two points of different rows. A floor at height h
// under a camera pitched by theta has 1/Z = a v + b with a = cos(theta) / (fy h) and
// b = (sin(theta) - cy cos(theta) / fy) / h: two samples fix a and b, hence theta
// and h, and the plane's normal (0, cos(theta), -sin(theta)).
FloorPlane LevelPlaneThrough(const Intrinsics& k, float v1, const Point3& p1, float v2, const Point3& p2) {
  FloorPlane p;
  if (v1 == v2 || p1.z <= 0 || p2.z <= 0) return p;
  const double a = (1.0 / p1.z - 1.0 / p2.z) / (v1 - v2);
  const double b = 1.0 / p1.z - a * v1;
  if (a <= 0) return p;                         // depth must shrink toward the image bottom
  const double c = a * k.fy, s = b + a * k.cy;  // both divided by h
  const double len = std::sqrt(c * c + s * s);
  p.normal = {0, static_cast<float>(c / len), static_cast<float>(-s / len)};
  p.offset_mm = static_cast<float>(1.0 / len);
  p.valid = true;
  return p;
}

// The samples' coordinates, one array each, for PlaneScore's vectorised blocks.
struct SampleColumns {
  std::vector<float> x, y, z;
  explicit SampleColumns(const std::vector<Point3>& pts) {
    x.reserve(pts.size()), y.reserve(pts.size()), z.reserve(pts.size());
    for (const Point3& p : pts) x.push_back(p.x), y.push_back(p.y), z.push_back(p.z);
  }
};

// The largest float <= d, and the smallest float >= d: a float f is <= d exactly when
// f <= FloatAtMost(d), and < d exactly when f < FloatAtLeast(d).
float FloatAtMost(double d) {
  const float f = static_cast<float>(d);
  return static_cast<double>(f) > d ? std::nextafter(f, -HUGE_VALF) : f;
}
float FloatAtLeast(double d) {
  const float f = static_cast<float>(d);
  return static_cast<double>(f) < d ? std::nextafter(f, HUGE_VALF) : f;
}

// Inliers minus twice the points clearly below the plane: the floor is the plane with
// nothing under it (box tops and tilted planes through floor and furniture have
// floor below them). Scored in blocks of points (a loop the compiler vectorises, each
// height computed as FloorPlane::HeightMm does); stops early, returning a score <=
// to_beat, once even every remaining point an inlier could not lift it above to_beat
// (only a better plane's score is needed exactly; that bound only falls, so checking
// it between blocks stops on the same planes' side as checking it at every point).
long PlaneScore(const SampleColumns& s, const FloorPlane& plane, double tol, long to_beat) {
  constexpr size_t kBlock = 64;
  const float within = FloatAtMost(tol), under = FloatAtLeast(-2 * tol);
  const float nx = plane.normal.x, ny = plane.normal.y, nz = plane.normal.z, offset = plane.offset_mm;
  const size_t n = s.x.size();
  const float *x = s.x.data(), *y = s.y.data(), *z = s.z.data();
  long score = 0;
  for (size_t start = 0; start < n; start += kBlock) {
    const long remaining = static_cast<long>(n - start);
    if (score + remaining <= to_beat) return score + remaining;
    int block = 0;
    for (size_t i = start, end = std::min(n, start + kBlock); i < end; ++i) {
      const float h = nx * x[i] + ny * y[i] + nz * z[i] + offset;
      block += static_cast<int>(std::fabs(h) <= within) - 2 * static_cast<int>(h < under);
    }
    score += block;
  }
  return score;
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

// The X and Z extent of points, mm, and whether it is a floor's: min_width_mm across
// and min_depth_span_mm deep.
struct Extent {
  float min_x = 1e9f, max_x = -1e9f, min_z = 1e9f, max_z = -1e9f;
  void Add(const Point3& p) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_z = std::min(min_z, p.z), max_z = std::max(max_z, p.z);
  }
  bool FloorSized(const FloorSearchOptions& o) const {
    return max_x - min_x >= o.min_width_mm && max_z - min_z >= o.min_depth_span_mm;
  }
};

// Whether the inliers span enough floor to be one (legs and feet do not).
bool SpansFloor(const std::vector<Point3>& pts, const FloorPlane& plane, const FloorSearchOptions& o) {
  Extent inliers;
  size_t n = 0;
  for (const Point3& p : pts) {
    if (std::fabs(plane.HeightMm(p)) > o.inlier_mm) continue;
    ++n;
    inliers.Add(p);
  }
  const double needed = o.min_inlier_share * static_cast<double>(pts.size());
  return static_cast<double>(n) >= std::max(needed, 3.0) && inliers.FloorSized(o);
}

// Whether the samples are floor-sized (SpansFloor asks it of a plane's inliers, a
// subset of them): when they are not, no plane can pass (a frame whose background is
// already removed has only the person's legs in its lower image).
bool SamplesSpanFloor(const std::vector<Point3>& pts, const FloorSearchOptions& o) {
  Extent all;
  for (const Point3& p : pts) all.Add(p);
  return all.FloorSized(o);
}

}  // namespace

FloorPlane FindFloorPlane(const DepthFrame& frame, const FloorSearchOptions& o) {
  const Samples samples = SampleLowerImage(frame, o);
  const std::vector<Point3>& pts = samples.points;
  FloorPlane best;
  if (pts.size() < 3 || !SamplesSpanFloor(pts, o)) return best;
  const double min_up = std::cos(o.max_tilt_deg * kPi / 180.0);
  const SampleColumns columns(pts);
  XorShift32 rng(o.seed);
  long best_score = 0;
  for (int it = 0; it < o.iterations; ++it) {
    const size_t a = rng.Below(pts.size());
    const size_t b = NearbySample(samples, a, rng);
    if (b == a) continue;
    const FloorPlane h = LevelPlaneThrough(frame.intrinsics, samples.row[a], pts[a], samples.row[b], pts[b]);
    if (!h.valid || h.normal.y < min_up || h.offset_mm < o.min_camera_height_mm) continue;
    const long score = PlaneScore(columns, h, o.inlier_mm, best_score);
    if (score > best_score) best_score = score, best = h;
  }
  if (!best.valid) return best;
  FloorPlane refined = Refine(pts, best, o.inlier_mm);
  if (refined.normal.y < min_up || refined.offset_mm < o.min_camera_height_mm) refined = best;
  if (!SpansFloor(pts, refined, o)) return FloorPlane{};
  return refined;
}

}  // namespace depthcap
