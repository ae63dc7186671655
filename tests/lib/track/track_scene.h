// Synthetic detection sequences with exact truth, for the tracker's tests: people on
// known paths, each frame's detections in an order that changes from frame to frame
// (so the order carries no identity), with the true person of each detection.
//
// A person is a 500 x 1700 mm upright board facing a 320x240 Kinect-v1-like camera
// (lib/core/depth_frame.h's intrinsics). With `occlusion`, nearer people hide what is
// behind them, widened on their left by the depth shadow of a 75 mm baseline: what
// segmentation would see is the largest visible piece of each person (centroid,
// box and pixel count of that piece), nothing when that piece is under 30% of the
// person's width. A box reaching the image's side columns (or beyond them) is
// at_side_edge: a person at |x| of about 1.2 m at 2.5 m depth.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/track/id_switches.h"
#include "lib/track/tracker.h"

namespace depthcap::test {

// Where a true person's centre is in frame f (mm, camera frame), or nothing when the
// person is out of view.
using Path = std::function<std::optional<Point3>(int f)>;

inline const Intrinsics& Camera() {
  static const Intrinsics k = Intrinsics::KinectV1(320, 240);
  return k;
}

constexpr double kBodyWidthMm = 500, kBodyHeightMm = 1700, kBaselineMm = 75, kMinVisibleShare = 0.3;

struct Columns {
  double u0 = 0, u1 = 0;  // image columns covered, [u0, u1)
  double width() const { return u1 - u0; }
};

inline Columns ColumnsOf(const Point3& p) {
  const Intrinsics& k = Camera();
  return {k.cx + (p.x - kBodyWidthMm / 2) * k.fx / p.z, k.cx + (p.x + kBodyWidthMm / 2) * k.fx / p.z};
}

// The detection of the columns `c` of a person at `p`.
inline Detection DetectionOf(const Point3& p, const Columns& c) {
  const Intrinsics& k = Camera();
  Detection d;
  d.centroid_mm = {static_cast<float>(((c.u0 + c.u1) / 2 - k.cx) * p.z / k.fx), p.y, p.z};
  d.median_depth_mm = static_cast<uint16_t>(std::lround(p.z));
  const double v0 = k.cy - (p.y + kBodyHeightMm / 2) * k.fy / p.z, v1 = k.cy - (p.y - kBodyHeightMm / 2) * k.fy / p.z;
  d.box = {static_cast<int>(std::floor(c.u0)), static_cast<int>(std::floor(v0)), static_cast<int>(std::ceil(c.u1)) - 1,
           static_cast<int>(std::ceil(v1)) - 1};
  d.pixel_count = static_cast<size_t>(std::lround(c.width() * (v1 - v0)));
  d.at_side_edge = AtSideEdge(d.box, 320);  // the box is not clipped: beyond the image is at its edge too
  return d;
}

inline Detection DetectionAt(const Point3& p) { return DetectionOf(p, ColumnsOf(p)); }

// The largest piece of `mine` not covered by `cover`, split as needed.
inline std::vector<Columns> Subtract(const std::vector<Columns>& pieces, const Columns& cover) {
  std::vector<Columns> out;
  for (const Columns& c : pieces) {
    if (cover.u1 <= c.u0 || cover.u0 >= c.u1) {
      out.push_back(c);
      continue;
    }
    if (cover.u0 > c.u0) out.push_back({c.u0, cover.u0});
    if (cover.u1 < c.u1) out.push_back({cover.u1, c.u1});
  }
  return out;
}

// What segmentation sees of the person at `p` with the others at `others` in view.
inline std::optional<Detection> SeenAs(const Point3& p, const std::vector<Point3>& others) {
  const Columns whole = ColumnsOf(p);
  std::vector<Columns> pieces = {whole};
  for (const Point3& q : others) {
    if (q.z >= p.z) continue;
    Columns cover = ColumnsOf(q);
    cover.u0 -= Camera().fx * kBaselineMm * (1.0 / q.z - 1.0 / p.z);  // the shadow band
    pieces = Subtract(pieces, cover);
  }
  if (pieces.empty()) return std::nullopt;
  const Columns best = *std::max_element(pieces.begin(), pieces.end(),
                                         [](const Columns& a, const Columns& b) { return a.width() < b.width(); });
  if (best.width() < kMinVisibleShare * whole.width()) return std::nullopt;
  return DetectionOf(p, best);
}

struct SceneFrame {
  std::vector<Detection> detections;
  std::vector<int> truth;  // true person of each detection
};

struct SceneMode {
  bool reverse = false;    // detections in the other rotating order
  bool occlusion = false;  // nearer people hide farther ones
};

inline SceneFrame MakeFrame(const std::vector<Path>& people, int f, SceneMode mode = {}) {
  std::vector<std::optional<Point3>> where;
  std::vector<Point3> in_view;
  for (const Path& p : people) {
    where.push_back(p(f));
    if (where.back()) in_view.push_back(*where.back());
  }
  SceneFrame s;
  const size_t n = people.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t turn = (k + static_cast<size_t>(f)) % n;
    const size_t person = mode.reverse ? n - 1 - turn : turn;
    if (!where[person]) continue;
    const std::optional<Detection> d =
        mode.occlusion ? SeenAs(*where[person], in_view) : std::optional<Detection>(DetectionAt(*where[person]));
    if (!d) continue;
    s.detections.push_back(*d);
    s.truth.push_back(static_cast<int>(person));
  }
  return s;
}

struct Played {
  std::vector<SceneFrame> scene;
  std::vector<TrackerFrame> out;
  IdSwitchCounter ids;
};

// Runs `frames` frames of the scene through the tracker; every Update must succeed.
inline Played Play(MultiTracker& tracker, const std::vector<Path>& people, int frames, SceneMode mode = {}) {
  Played p;
  for (int f = 0; f < frames; ++f) {
    p.scene.push_back(MakeFrame(people, f, mode));
    Result<TrackerFrame> out = tracker.Update(p.scene.back().detections);
    INFO("frame " << f);
    REQUIRE(out.ok());
    REQUIRE(p.ids.AddFrame(p.scene.back().truth, *out).ok());
    p.out.push_back(std::move(*out));
  }
  return p;
}

// The user id that matched person `person` in frame f of a played scene; 0 = none.
inline int UserOf(const Played& p, int f, int person) {
  const size_t i = static_cast<size_t>(f);
  for (const TrackedUser& u : p.out[i].users) {
    if (u.matched && p.scene[i].truth[*u.matched] == person) return u.id;
  }
  return 0;
}

// Frames of a played scene in which person `person` was detected.
inline int FramesSeen(const Played& p, int person) {
  int n = 0;
  for (const SceneFrame& s : p.scene) n += static_cast<int>(std::count(s.truth.begin(), s.truth.end(), person));
  return n;
}

// A straight walk: start + step * f, always in view.
inline Path Line(Point3 start, Point3 step) {
  return [=](int f) -> std::optional<Point3> {
    const float t = static_cast<float>(f);
    return Point3{start.x + step.x * t, start.y + step.y * t, start.z + step.z * t};
  };
}

// `path`, out of view in frames [from, to].
inline Path Hidden(Path path, int from, int to) {
  return [=](int f) -> std::optional<Point3> {
    if (f >= from && f <= to) return std::nullopt;
    return path(f);
  };
}

// A small deterministic noise in [-1, 1] from (seed, f), the same on every machine.
inline float Noise(uint32_t seed, int f) {
  uint32_t h = seed * 2654435761u ^ static_cast<uint32_t>(f) * 40503u;
  h ^= h >> 15;
  h *= 2246822519u;
  h ^= h >> 13;
  return static_cast<float>(h % 2001u) / 1000.0f - 1.0f;
}

// `path` with up to `mm` of jitter on each coordinate.
inline Path Jittered(Path path, uint32_t seed, float mm) {
  return [=](int f) -> std::optional<Point3> {
    std::optional<Point3> p = path(f);
    if (!p) return p;
    p->x += mm * Noise(seed, f);
    p->y += mm * Noise(seed + 1, f);
    p->z += mm * Noise(seed + 2, f);
    return p;
  };
}

}  // namespace depthcap::test
