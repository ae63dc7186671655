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

// The sensor model's random numbers: integer-only, so a seed gives the same frame on
// every platform. A pixel's numbers come from a 32-bit hash of (seed, stream, pixel
// index) (Chris Wellons' lowbias32 finaliser), so they do not depend on order.
uint32_t Hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}
uint32_t PixelHash(uint32_t stream_key, size_t index) {
  return Hash32(stream_key ^ (static_cast<uint32_t>(index) * 0x9E3779B1u));
}
uint32_t StreamKey(uint32_t seed, uint32_t stream) { return Hash32(Hash32(seed) + stream * 0x85EBCA77u); }

// Standard normal samples in Q12 (4096 = 1), each the sum of 12 uniform 12-bit
// integers minus their mean (Irwin-Hall: mean 0, variance 1, tails to +-6), drawn by
// xorshift32 from a fixed seed; a pixel picks one by 12 bits of its hash.
constexpr int kGaussianBits = 12;
constexpr size_t kGaussianCount = size_t{1} << kGaussianBits;
struct GaussianTable {
  int16_t q12[kGaussianCount];
};
constexpr GaussianTable MakeGaussianTable() {
  GaussianTable t{};
  uint32_t state = 0x6A09E667u;
  for (size_t i = 0; i < kGaussianCount; ++i) {
    int32_t sum = 0;
    for (int k = 0; k < 12; ++k) {
      state ^= state << 13, state ^= state >> 17, state ^= state << 5;
      sum += static_cast<int32_t>(state >> 20);  // 0..4095
    }
    t.q12[i] = static_cast<int16_t>(sum - 12 * 2048 + 6);  // sum of (u + 0.5) - 6, in Q12
  }
  return t;
}
constexpr GaussianTable kGaussian = MakeGaussianTable();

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
  const double hi[3] = {b.center_x_mm + b.width_mm / 2.0, b.elevation_mm + b.height_mm,
                        b.center_z_mm + b.depth_mm / 2.0};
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

// Structured-light shadows on one row: the projector sits baseline_mm to the camera's
// right, so a pixel is unlit when a nearer pixel to its right projects to its left in
// the projector's image. `fb` = fx * baseline_mm.
void CastRowShadows(uint16_t* row, int width, double fb) {
  double lowest = kNoHit;
  for (int u = width - 1; u >= 0; --u) {
    uint16_t& z = row[u];
    if (z == 0) continue;
    const double up = u - fb / z;
    if (up > lowest + 0.5)
      z = 0;
    else
      lowest = std::min(lowest, up);
  }
}

// Whether z is the far side (> 5% deeper) of a depth edge with neighbour zn.
bool FarSide(uint16_t z, uint16_t zn) { return zn != 0 && z > zn + zn / 20; }

// The sensor model's per-frame constants, in integers.
struct NoiseModel {
  uint32_t dropout_q20 = 0;       // dropout_rate * 2^20
  uint32_t edge_dropout_q20 = 0;  // edge_dropout_rate * 2^20
  int64_t sigma_q40 = 0;          // noise_per_m2_mm / 1e6 * 2^40: sigma = this * Z^2 / 2^40 mm
  int64_t disparity = 0;          // C (mm * disparity units); 0 = no quantisation
  uint32_t drop_key = 0, edge_key = 0, noise_key = 0;
};

uint32_t RateQ20(double rate) { return static_cast<uint32_t>(std::clamp(rate, 0.0, 1.0) * 1048576.0 + 0.5); }

NoiseModel MakeNoiseModel(const SensorModel& s, uint32_t seed) {
  NoiseModel m;
  m.dropout_q20 = RateQ20(s.dropout_rate);
  m.edge_dropout_q20 = RateQ20(s.edge_dropout_rate);
  m.sigma_q40 = static_cast<int64_t>(std::max(0.0, s.noise_per_m2_mm) * (1099511627776.0 / 1e6) + 0.5);
  m.disparity = s.disparity_constant > 0 ? static_cast<int64_t>(s.disparity_constant + 0.5) : 0;
  m.drop_key = StreamKey(seed, 1), m.edge_key = StreamKey(seed, 2), m.noise_key = StreamKey(seed, 3);
  return m;
}

// z plus Gaussian noise of sigma = sigma_q40 * z^2 / 2^40 mm (table sample g), then
// quantised to Z = C / round(C / Z); integers only. 0 when the result is not positive.
uint16_t NoisyDepth(uint16_t z, int32_t g_q12, const NoiseModel& m) {
  const int64_t z64 = z;
  const int64_t sigma_q12 = (m.sigma_q40 * z64 * z64 + (int64_t{1} << 27)) >> 28;
  const int64_t noisy_q12 = (z64 << 12) + ((sigma_q12 * g_q12) >> 12);
  if (noisy_q12 <= 0) return 0;
  int64_t out;
  if (m.disparity > 0) {
    const int64_t steps = std::max<int64_t>(1, ((m.disparity << 12) + noisy_q12 / 2) / noisy_q12);
    out = (m.disparity + steps / 2) / steps;
  } else {
    out = (noisy_q12 + 2048) >> 12;
  }
  return static_cast<uint16_t>(std::min<int64_t>(out, 65535));
}

}  // namespace

DepthFrame RenderRoomIdeal(const RoomSpec& room, const Intrinsics& k, int width, int height) {
  DepthFrame f(width, height, k);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) f.at(u, v) = ToDepth(NearestHit(room, PixelRay(room, k, u, v)));
  return f;
}

void ApplySensorModel(DepthFrame& f, const SensorModel& s, uint32_t seed, const Mask* measured) {
  const int w = f.width, h = f.height;
  if (w <= 0 || h <= 0) return;
  const NoiseModel m = MakeNoiseModel(s, seed);
  const double fb = f.intrinsics.fx * s.baseline_mm;
  const size_t width = static_cast<size_t>(w);
  // Edge dropout looks at the shadowed but not yet dropped depths of a pixel's four
  // neighbours: the rows above and here are kept as they were, the row below is
  // shadowed one step ahead and not yet touched.
  std::vector<uint16_t> above(width, 0), here(width, 0);
  if (s.projector_shadows) CastRowShadows(f.depth_mm.data(), w, fb);
  for (int v = 0; v < h; ++v) {
    uint16_t* row = f.depth_mm.data() + static_cast<size_t>(v) * width;
    const uint16_t* below = v + 1 < h ? row + width : nullptr;
    if (below && s.projector_shadows) CastRowShadows(row + width, w, fb);
    std::copy(row, row + width, here.begin());
    for (int u = 0; u < w; ++u) {
      const uint16_t z = here[static_cast<size_t>(u)];
      if (z == 0) continue;
      const size_t i = static_cast<size_t>(v) * width + static_cast<size_t>(u);
      const uint32_t r = PixelHash(m.drop_key, i);
      if ((r & 0xFFFFFu) < m.dropout_q20) {
        row[u] = 0;
        continue;
      }
      if (m.edge_dropout_q20 > 0) {
        const size_t c = static_cast<size_t>(u);
        const bool far_side = (u + 1 < w && FarSide(z, here[c + 1])) || (u > 0 && FarSide(z, here[c - 1])) ||
                              (below && FarSide(z, below[c])) || (v > 0 && FarSide(z, above[c]));
        if (far_side && (PixelHash(m.edge_key, i) & 0xFFFFFu) < m.edge_dropout_q20) {
          row[u] = 0;
          continue;
        }
      }
      uint16_t out = z;
      if (!measured || !measured->data[i]) out = NoisyDepth(z, kGaussian.q12[r >> (32 - kGaussianBits)], m);
      row[u] = out < s.min_range_mm || out > s.max_range_mm ? uint16_t{0} : out;
    }
    std::swap(above, here);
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
  room.back_wall_mm = std::max(d.In(3000, 4500), person_z_mm + 1000);
  for (int i = d.Count(1, 2); i > 0; --i) {  // nearer than the person, low, to a side
    const double w = d.In(300, 700);
    const double x = person_x_mm + d.Side() * (w / 2 + d.In(200, 900));
    room.boxes.push_back(MakeBox(d, x, person_z_mm - d.In(600, 1300), w, d.In(300, 650)));
  }
  for (int i = d.Count(1, 2); i > 0; --i) {  // about the person's depth, beside them
    const double w = d.In(300, 800);
    const double x = person_x_mm + d.Side() * (w / 2 + d.In(700, 1400));
    room.boxes.push_back(MakeBox(d, x, person_z_mm + d.In(-300, 300), w, d.In(400, 1200)));
  }
  for (int i = d.Count(1, 3); i > 0; --i) {  // behind the person
    const double z = d.In(person_z_mm + 700, std::max(person_z_mm + 800, room.back_wall_mm - 300));
    room.boxes.push_back(MakeBox(d, d.In(-2000, 2000), z, d.In(300, 1200), d.In(400, 1800)));
  }
  return room;
}

}  // namespace depthcap
