#include "lib/synth/room.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace depthcap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNoHit = std::numeric_limits<double>::infinity();

// splitmix64: counter-based, so pixel i's random numbers do not depend on order.
uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
// Uniform in [0, 1) from (seed, stream, index).
double Uniform(uint32_t seed, uint64_t stream, uint64_t index) {
  const uint64_t r = Mix(Mix((static_cast<uint64_t>(seed) << 32) ^ stream) ^ index);
  return static_cast<double>(r >> 11) * (1.0 / 9007199254740992.0);
}
double Gaussian(uint32_t seed, uint64_t stream, uint64_t index) {
  const double u1 = std::max(Uniform(seed, stream, 2 * index), 1e-12);
  const double u2 = Uniform(seed, stream, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

struct Ray {
  double ox, oy, oz;  // world, mm
  double dx, dy, dz;  // world; the camera-frame direction has z = 1, so t = depth
};

Ray PixelRay(const RoomSpec& room, const Intrinsics& k, int u, int v) {
  const double th = room.camera_pitch_deg * kPi / 180.0;
  const double cx = (u - k.cx) / k.fx, cy = (k.cy - v) / k.fy;
  return {0, room.camera_height_mm, 0, cx, cy * std::cos(th) - std::sin(th), cy * std::sin(th) + std::cos(th)};
}

// Slab test: the nearest t > 0 at which the ray enters the box.
double HitBox(const Ray& r, const RoomBox& b) {
  const double lo[3] = {b.center_x_mm - b.width_mm / 2.0, b.elevation_mm, b.center_z_mm - b.depth_mm / 2.0};
  const double hi[3] = {b.center_x_mm + b.width_mm / 2.0, b.elevation_mm + b.height_mm, b.center_z_mm + b.depth_mm / 2.0};
  const double o[3] = {r.ox, r.oy, r.oz}, d[3] = {r.dx, r.dy, r.dz};
  double t0 = 0, t1 = kNoHit;
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kNoHit;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return kNoHit;
  }
  return t0 > 0 ? t0 : kNoHit;
}

double NearestHit(const RoomSpec& room, const Ray& r) {
  double t = kNoHit;
  if (r.dy < 0) t = std::min(t, -r.oy / r.dy);
  if (r.dz > 0) t = std::min(t, room.back_wall_mm / r.dz);
  for (const RoomBox& b : room.boxes) t = std::min(t, HitBox(r, b));
  return t;
}

uint16_t ToDepth(double t) {
  if (!(t < 65535.0)) return 0;
  return static_cast<uint16_t>(std::lround(t));
}

// Structured-light shadows: the projector sits baseline_mm to the camera's right, so
// a pixel is unlit when a nearer pixel to its right projects to its left in the
// projector's image.
void CastShadows(DepthFrame& f, double baseline_mm) {
  const double fb = f.intrinsics.fx * baseline_mm;
  for (int v = 0; v < f.height; ++v) {
    double lowest = kNoHit;
    for (int u = f.width - 1; u >= 0; --u) {
      uint16_t& z = f.at(u, v);
      if (z == 0) continue;
      const double up = u - fb / z;
      if (up > lowest + 0.5) z = 0;
      else lowest = std::min(lowest, up);
    }
  }
}

// Drops, at random, the far pixel of 4-neighbour pairs whose depths differ by > 5%.
void DropEdges(DepthFrame& f, double rate, uint32_t seed) {
  if (rate <= 0) return;
  const DepthFrame src = f;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const uint16_t z = src.at(u, v);
      if (z == 0) continue;
      bool far_side = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int n = 0; n < 4 && !far_side; ++n) {
        const int nu = u + du[n], nv = v + dv[n];
        if (nu < 0 || nv < 0 || nu >= f.width || nv >= f.height) continue;
        const uint16_t zn = src.at(nu, nv);
        far_side = zn != 0 && z > zn + zn / 20;
      }
      if (far_side && Uniform(seed, 2, f.index(u, v)) < rate) f.at(u, v) = 0;
    }
  }
}

uint16_t Quantise(double z, double c) {
  if (c <= 0 || z <= 0) return ToDepth(z);
  const double steps = std::max(1.0, std::round(c / z));
  return ToDepth(c / steps);
}

}  // namespace

DepthFrame RenderRoomIdeal(const RoomSpec& room, const Intrinsics& k, int width, int height) {
  DepthFrame f(width, height, k);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) f.at(u, v) = ToDepth(NearestHit(room, PixelRay(room, k, u, v)));
  return f;
}

void ApplySensorModel(DepthFrame& f, const SensorModel& s, uint32_t seed, const Mask* measured) {
  if (s.projector_shadows) CastShadows(f, s.baseline_mm);
  DropEdges(f, s.edge_dropout_rate, seed);
  for (size_t i = 0; i < f.depth_mm.size(); ++i) {
    uint16_t& z = f.depth_mm[i];
    if (z == 0) continue;
    if (Uniform(seed, 1, i) < s.dropout_rate) {
      z = 0;
      continue;
    }
    if (!measured || !measured->data[i]) {
      const double zm = z * 0.001;
      const double noisy = z + s.noise_per_m2_mm * zm * zm * Gaussian(seed, 3, i);
      z = Quantise(noisy, s.disparity_constant);
    }
    if (z < s.min_range_mm || z > s.max_range_mm) z = 0;
  }
}

DepthFrame RenderRoom(const RoomSpec& room, const Intrinsics& k, int width, int height, uint32_t seed) {
  DepthFrame f = RenderRoomIdeal(room, k, width, height);
  ApplySensorModel(f, room.sensor, seed, nullptr);
  return f;
}

Point3 CameraToWorld(const RoomSpec& room, const Point3& p) {
  const double th = room.camera_pitch_deg * kPi / 180.0;
  const double y = p.y * std::cos(th) - p.z * std::sin(th) + room.camera_height_mm;
  const double z = p.y * std::sin(th) + p.z * std::cos(th);
  return {p.x, static_cast<float>(y), static_cast<float>(z)};
}

namespace {

// Draws uniform numbers in sequence from one seed.
class Dice {
 public:
  explicit Dice(uint32_t seed) : seed_(seed) {}
  double In(double lo, double hi) { return lo + (hi - lo) * Uniform(seed_, 7, n_++); }
  int Count(int lo, int hi) { return std::min(hi, lo + static_cast<int>(In(0, hi - lo + 1))); }
  double Side() { return In(0, 1) < 0.5 ? -1.0 : 1.0; }

 private:
  uint32_t seed_;
  uint64_t n_ = 0;
};

RoomBox MakeBox(Dice& d, double x, double z, double w, double h) {
  RoomBox b;
  b.center_x_mm = static_cast<float>(x);
  b.center_z_mm = static_cast<float>(z);
  b.width_mm = static_cast<float>(w);
  b.height_mm = static_cast<float>(h);
  b.depth_mm = static_cast<float>(d.In(300, 600));
  return b;
}

}  // namespace

RoomSpec RandomRoom(uint32_t seed, double person_x_mm, double person_z_mm) {
  Dice d(seed);
  RoomSpec room;
  room.camera_height_mm = d.In(700, 1300);
  room.camera_pitch_deg = d.In(0, 8);
  room.back_wall_mm = std::max(d.In(3000, 4500), person_z_mm + 700);
  for (int i = d.Count(1, 2); i > 0; --i) {  // nearer than the person, low, to a side
    const double w = d.In(300, 700);
    const double x = person_x_mm + d.Side() * (w / 2 + d.In(200, 900));
    room.boxes.push_back(MakeBox(d, x, person_z_mm - d.In(600, 1300), w, d.In(300, 650)));
  }
  for (int i = d.Count(1, 2); i > 0; --i) {  // about the person's depth, beside them
    const double w = d.In(300, 800);
    const double x = person_x_mm + d.Side() * (w / 2 + d.In(500, 1300));
    room.boxes.push_back(MakeBox(d, x, person_z_mm + d.In(-300, 300), w, d.In(500, 1800)));
  }
  for (int i = d.Count(1, 3); i > 0; --i) {  // behind the person
    const double z = d.In(person_z_mm + 500, std::max(person_z_mm + 600, room.back_wall_mm - 300));
    room.boxes.push_back(MakeBox(d, d.In(-2000, 2000), z, d.In(300, 1200), d.In(400, 2000)));
  }
  return room;
}

}  // namespace depthcap
