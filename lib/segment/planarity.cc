#include "lib/segment/planarity.h"

#include <algorithm>
#include <cmath>

namespace depthcap {
namespace {

struct Sample {
  Point3 p;
  float tolerance_mm;
};

std::vector<Sample> SubsampleRegion(const DepthFrame& f, const RegionLabels& labels, size_t region,
                                    const PlanarityOptions& o) {
  const Region& r = labels.regions[region];
  const double ratio = static_cast<double>(r.pixel_count) / std::max(1, o.max_points);
  const int step = std::max(1, static_cast<int>(std::sqrt(ratio)));
  std::vector<Sample> s;
  for (int v = r.min_v; v <= r.max_v; v += step) {
    const int32_t* label = &labels.label[labels.index(r.min_u, v)];  // label[u - r.min_u]: pixel u
    for (int u = r.min_u; u <= r.max_u; u += step) {
      const size_t i = f.index(u, v);
      if (label[u - r.min_u] != static_cast<int32_t>(region) || f.depth_mm[i] == 0) continue;
      const float z = f.depth_mm[i];
      const float zm = z * 0.001f;
      s.push_back({Unproject(f.intrinsics, static_cast<float>(u), static_cast<float>(v), z),
                   static_cast<float>(o.base_mm + o.per_m2_mm * zm * zm)});
    }
  }
  return s;
}

bool PlaneThrough(const Point3& a, const Point3& b, const Point3& c, double n[4]) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  n[0] = uy * vz - uz * vy, n[1] = uz * vx - ux * vz, n[2] = ux * vy - uy * vx;
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len < 1e-6) return false;
  for (int k = 0; k < 3; ++k) n[k] /= len;
  n[3] = -(n[0] * a.x + n[1] * a.y + n[2] * a.z);
  return true;
}

bool OnPlane(const Sample& q, const double n[4]) {
  return std::fabs(n[0] * q.p.x + n[1] * q.p.y + n[2] * q.p.z + n[3]) <= q.tolerance_mm;
}

// Samples as columns (doubles, as OnPlane computes in), for a count the compiler
// vectorises.
struct SampleColumns {
  std::vector<double> x, y, z, tolerance_mm;

  void Take(const std::vector<Sample>& s, const std::vector<size_t>& which) {
    x.resize(which.size()), y.resize(which.size()), z.resize(which.size()), tolerance_mm.resize(which.size());
    for (size_t k = 0; k < which.size(); ++k) {
      const Sample& q = s[which[k]];
      x[k] = q.p.x, y[k] = q.p.y, z[k] = q.p.z, tolerance_mm[k] = q.tolerance_mm;
    }
  }
  size_t size() const { return x.size(); }
};

// How many of columns [begin, end) are on the plane: OnPlane's test, the same
// arithmetic per sample.
size_t CountOnPlane(const SampleColumns& c, size_t begin, size_t end, const double n[4]) {
  const double a = n[0], b = n[1], cz = n[2], d = n[3];
  const double* __restrict x = c.x.data();
  const double* __restrict y = c.y.data();
  const double* __restrict z = c.z.data();
  const double* __restrict tol = c.tolerance_mm.data();
  int64_t on = 0;
  for (size_t i = begin; i < end; ++i) on += std::fabs(a * x[i] + b * y[i] + cz * z[i] + d) <= tol[i] ? 1 : 0;
  return static_cast<size_t>(on);
}

// Samples counted between checks whether a plane can still beat the best.
constexpr size_t kCountBlock = 64;

}  // namespace

std::vector<double> PlaneShares(const DepthFrame& frame, const RegionLabels& labels, size_t region,
                                const PlanarityOptions& o) {
  std::vector<double> shares(static_cast<size_t>(std::max(1, o.planes)), 0.0);
  const std::vector<Sample> s = SubsampleRegion(frame, labels, region, o);
  if (s.size() < 3) return shares;
  uint32_t state = o.seed;
  auto next = [&state](size_t n) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return static_cast<size_t>(state % static_cast<uint32_t>(n));
  };
  std::vector<uint8_t> taken(s.size(), 0);
  SampleColumns columns;
  size_t explained = 0;
  for (size_t plane = 0; plane < shares.size(); ++plane) {
    if (plane > 0) shares[plane] = shares[plane - 1];
    std::vector<size_t> free;  // samples no earlier plane explains
    for (size_t i = 0; i < s.size(); ++i)
      if (!taken[i]) free.push_back(i);
    if (free.size() < 3) break;
    columns.Take(s, free);
    const size_t reach = std::max<size_t>(3, free.size() / 20);  // "nearby" in scan order
    size_t best = 0;
    double best_plane[4] = {0, 0, 0, 0};
    for (int h = 0; h < o.hypotheses; ++h) {
      const size_t a = next(free.size());
      const size_t b = std::min(free.size() - 1, a + 1 + next(reach));
      const size_t c = a >= reach ? a - 1 - next(reach) : std::min(free.size() - 1, b + 1 + next(reach));
      double n[4];
      if (b == a || c == a || c == b || !PlaneThrough(s[free[a]].p, s[free[b]].p, s[free[c]].p, n)) continue;
      // Counted, a block at a time, until even the samples left could not lift it
      // above the best so far (only a better plane's count is needed; once a count
      // cannot, it never can, so checking per block decides as checking per sample).
      size_t inliers = 0;
      for (size_t begin = 0; begin < columns.size(); begin += kCountBlock) {
        if (inliers + (columns.size() - begin) <= best) break;
        inliers += CountOnPlane(columns, begin, std::min(columns.size(), begin + kCountBlock), n);
      }
      if (inliers > best) best = inliers, std::copy(n, n + 4, best_plane);
    }
    if (best == 0) break;
    for (size_t i : free) taken[i] = OnPlane(s[i], best_plane);
    explained += best;
    shares[plane] = static_cast<double>(explained) / static_cast<double>(s.size());
  }
  for (size_t k = 1; k < shares.size(); ++k) shares[k] = std::max(shares[k], shares[k - 1]);
  return shares;
}

}  // namespace depthcap
