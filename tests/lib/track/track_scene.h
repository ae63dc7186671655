// Synthetic detection sequences with exact truth, for the tracker's tests: people on
// known paths, each frame's detections in an order that changes from frame to frame
// (so the order carries no identity), with the true person of each detection.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "lib/track/id_switches.h"
#include "lib/track/tracker.h"

namespace depthcap::test {

// Where a true person is in frame f (mm, camera frame), or nothing when not seen.
using Path = std::function<std::optional<Point3>(int f)>;

inline Detection DetectionAt(const Point3& p) {
  Detection d;
  d.centroid_mm = p;
  d.median_depth_mm = static_cast<uint16_t>(std::lround(p.z));
  d.box = {100, 50, 180, 400};
  d.pixel_count = 9000;
  return d;
}

struct SceneFrame {
  std::vector<Detection> detections;
  std::vector<int> truth;  // true person of each detection
};

inline SceneFrame MakeFrame(const std::vector<Path>& people, int f, bool reverse = false) {
  SceneFrame s;
  const size_t n = people.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t person = reverse ? n - 1 - (k + static_cast<size_t>(f)) % n : (k + static_cast<size_t>(f)) % n;
    const std::optional<Point3> p = people[person](f);
    if (!p) continue;
    s.detections.push_back(DetectionAt(*p));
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
inline Played Play(MultiTracker& tracker, const std::vector<Path>& people, int frames, bool reverse = false) {
  Played p;
  for (int f = 0; f < frames; ++f) {
    p.scene.push_back(MakeFrame(people, f, reverse));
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

// A straight walk: start + step * f, always seen.
inline Path Line(Point3 start, Point3 step) {
  return [=](int f) -> std::optional<Point3> {
    const float t = static_cast<float>(f);
    return Point3{start.x + step.x * t, start.y + step.y * t, start.z + step.z * t};
  };
}

// `path`, not seen in frames [from, to].
inline Path Hidden(Path path, int from, int to) {
  return [=](int f) -> std::optional<Point3> {
    if (f >= from && f <= to) return std::nullopt;
    return path(f);
  };
}

}  // namespace depthcap::test
