// Time per frame of MorphologicalSkeleton on a drawn figure (arms out, legs apart),
// at the two Kinect resolutions.
#include <benchmark/benchmark.h>

#include "lib/skeleton/morphological_skeleton.h"
#include "tests/support/stick_figure.h"

namespace {

void BM_MorphologicalSkeleton(benchmark::State& state) {
  const int scale = static_cast<int>(state.range(0));
  const int width = 320 * scale, height = 240 * scale;
  depthcap::DepthFrame frame(width, height, depthcap::Intrinsics::KinectV1(width, height));
  depthcap::Mask mask(width, height);
  const auto figure = depthcap::testing::Scaled(depthcap::testing::ArmsOutFigure(), static_cast<float>(scale));
  depthcap::testing::DrawFigure(figure, 2500, &frame, &mask);
  for (auto _ : state) {
    auto skeleton = depthcap::MorphologicalSkeleton(frame, mask);
    benchmark::DoNotOptimize(skeleton);
  }
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height));
}
BENCHMARK(BM_MorphologicalSkeleton)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
