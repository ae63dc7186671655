// The generated rooms' cost per frame: ApplySensorModel (the virtual camera runs it
// on every frame at 30 fps) at the Kinect's two depth resolutions, and the ideal
// render for comparison.
#include <benchmark/benchmark.h>

#include "lib/synth/room.h"

namespace depthcap {
namespace {

void BM_ApplySensorModel(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const RoomSpec room = RandomRoom(7, 0, 2600);
  const DepthFrame ideal = RenderRoomIdeal(room, Intrinsics::KinectV1(w, h), w, h);
  uint32_t seed = 1;
  for (auto _ : state) {
    state.PauseTiming();
    DepthFrame f = ideal;
    state.ResumeTiming();
    ApplySensorModel(f, room.sensor, seed++, nullptr);
    benchmark::DoNotOptimize(f.depth_mm.data());
  }
  state.SetItemsProcessed(state.iterations() * w * h);
}
BENCHMARK(BM_ApplySensorModel)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_RenderRoomIdeal(benchmark::State& state) {
  const RoomSpec room = RandomRoom(7, 0, 2600);
  for (auto _ : state) benchmark::DoNotOptimize(RenderRoomIdeal(room, Intrinsics::KinectV1(320, 240), 320, 240));
}
BENCHMARK(BM_RenderRoomIdeal)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace depthcap

BENCHMARK_MAIN();
