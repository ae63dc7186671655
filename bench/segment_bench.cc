// SegmentPerson per frame on a furnished generated room with a box person, at the
// Kinect's two depth resolutions.
#include <benchmark/benchmark.h>

#include "lib/segment/segment.h"
#include "lib/synth/room.h"

namespace depthcap {
namespace {

// A room whose furniture includes a person-sized stack of boxes at 2.6 m.
DepthFrame Scene(int width, int height) {
  RoomSpec room = RandomRoom(7, 0, 2600);
  room.boxes.push_back(RoomBox{0, 2600, 420, 240, 900, 800});   // torso and head
  room.boxes.push_back(RoomBox{-100, 2660, 140, 200, 820, 0});  // legs
  room.boxes.push_back(RoomBox{100, 2660, 140, 200, 820, 0});
  room.boxes.push_back(RoomBox{260, 2450, 110, 500, 110, 1300});  // an arm forward
  return RenderRoom(room, Intrinsics::KinectV1(width, height), width, height, 3);
}

void BM_SegmentPerson(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const DepthFrame frame = Scene(w, h);
  for (auto _ : state) {
    Result<Segmentation> seg = SegmentPerson(frame);
    benchmark::DoNotOptimize(seg);
  }
}
BENCHMARK(BM_SegmentPerson)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_IterativeThreshold(benchmark::State& state) {
  const DepthFrame frame = Scene(320, 240);
  const std::vector<uint32_t> hist = DepthHistogram(frame);
  for (auto _ : state) benchmark::DoNotOptimize(IterativeThreshold(hist));
}
BENCHMARK(BM_IterativeThreshold)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace depthcap

BENCHMARK_MAIN();
