// Time of MultiTracker::Update (lib/track/tracker.h) per frame.
//
//   BM_TrackerUpdate/N   N people (1, 2, 4, 6; max_users 6) walking left and right
//                        across each other at depths 400 mm apart, 30 fps-like steps;
//                        counter `id_switches` = switches over one pass of the
//                        sequence (IdSwitchCounter), which must be 0.
//   BM_TrackerOverCapacity  10 detections a frame, max_users 4: the nearest-4
//                        selection and 6 drops a frame.
//
// The sequence is periodic (240 frames), so the tracker runs on without a jump.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lib/track/id_switches.h"
#include "lib/track/tracker.h"

namespace {

using namespace depthcap;

constexpr int kPeriod = 240;

struct Sequence {
  std::vector<std::vector<Detection>> frames;
  std::vector<std::vector<int>> truth;
};

// Person i at depth 2000 + 400 i mm, x swinging +-1500 mm, each with its own phase;
// the detections of a frame in an order that rotates with the frame.
Sequence Walkers(int people) {
  Sequence s;
  const double w = 2.0 * 3.14159265358979 / kPeriod;
  for (int f = 0; f < kPeriod; ++f) {
    std::vector<Detection> frame;
    std::vector<int> truth;
    for (int k = 0; k < people; ++k) {
      const int i = (k + f) % people;
      Detection d;
      const float x = static_cast<float>(1500.0 * std::sin(w * f + 1.3 * i)), z = static_cast<float>(2000 + 400 * i);
      d.centroid_mm = {x, 0.0f, z};
      d.median_depth_mm = static_cast<uint16_t>(z);
      // A 500 x 1700 mm person seen by a 320x240 Kinect-like camera (f = 285 px).
      const float px = 285.0f / z;
      d.box = {static_cast<int>(160 + (x - 250) * px), static_cast<int>(121 - 850 * px),
               static_cast<int>(160 + (x + 250) * px), static_cast<int>(121 + 850 * px)};
      d.pixel_count = static_cast<size_t>(500 * 1700 * px * px);
      frame.push_back(d);
      truth.push_back(i);
    }
    s.frames.push_back(std::move(frame));
    s.truth.push_back(std::move(truth));
  }
  return s;
}

MultiTracker MakeTracker(int max_users) {
  TrackerOptions o;
  o.max_users = max_users;
  return std::move(MultiTracker::Create(o).value());
}

size_t CountSwitches(const Sequence& s, int max_users) {
  MultiTracker t = MakeTracker(max_users);
  IdSwitchCounter ids;
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t f = 0; f < s.frames.size(); ++f) {
      Result<TrackerFrame> out = t.Update(s.frames[f]);
      if (!out.ok() || !ids.AddFrame(s.truth[f], *out).ok()) return SIZE_MAX;
    }
  }
  return ids.switches();
}

void RunTracker(benchmark::State& state, const Sequence& s, int max_users) {
  MultiTracker t = MakeTracker(max_users);
  size_t f = 0;
  for (auto _ : state) {
    Result<TrackerFrame> out = t.Update(s.frames[f]);
    benchmark::DoNotOptimize(out);
    f = (f + 1) % s.frames.size();
  }
  state.counters["dropped_per_frame"] =
      benchmark::Counter(static_cast<double>(t.dropped_total()) / static_cast<double>(state.iterations()));
}

void BM_TrackerUpdate(benchmark::State& state) {
  const Sequence s = Walkers(static_cast<int>(state.range(0)));
  RunTracker(state, s, kMaxTrackedUsers);
  state.counters["id_switches"] = static_cast<double>(CountSwitches(s, kMaxTrackedUsers));
}
BENCHMARK(BM_TrackerUpdate)->Arg(1)->Arg(2)->Arg(4)->Arg(6);

void BM_TrackerOverCapacity(benchmark::State& state) { RunTracker(state, Walkers(10), 4); }
BENCHMARK(BM_TrackerOverCapacity);

}  // namespace

BENCHMARK_MAIN();
