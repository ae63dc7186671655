// Contour extraction + fixed-point Fourier descriptor on generated person masks at
// 320x240 and 640x480, and the side/top projection descriptors of a box person
// ray-cast at 320x240 (hermetic: no data files).
//   ninja -C build depthcap_descriptor_bench && build/bench/depthcap_descriptor_bench
#include <benchmark/benchmark.h>

#include <cstdint>

#include "lib/contour/contour.h"
#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/projection.h"
#include "tests/support/box_person.h"

namespace {

using depthcap::Mask;

void FillEllipse(Mask* m, int cu, int cv, int a, int b) {
  for (int v = 0; v < m->height; ++v)
    for (int u = 0; u < m->width; ++u) {
      const int64_t du = u - cu, dv = v - cv;
      if (du * du * b * b + dv * dv * a * a <= int64_t{a} * a * b * b) m->at(u, v) = 1;
    }
}

void FillRect(Mask* m, int u0, int v0, int u1, int v1) {
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) m->at(u, v) = 1;
}

// A person filling about two thirds of the image height; s = 1 at 320x240.
Mask PersonMask(int s) {
  Mask m(320 * s, 240 * s);
  FillEllipse(&m, 160 * s, 40 * s, 14 * s, 18 * s);
  FillRect(&m, 135 * s, 58 * s, 185 * s, 140 * s);
  FillRect(&m, 95 * s, 60 * s, 134 * s, 70 * s);
  FillRect(&m, 186 * s, 62 * s, 198 * s, 135 * s);
  FillRect(&m, 138 * s, 141 * s, 156 * s, 225 * s);
  FillRect(&m, 164 * s, 141 * s, 182 * s, 225 * s);
  return m;
}

void BM_ExtractContour(benchmark::State& state) {
  const Mask mask = PersonMask(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(depthcap::ExtractContour(mask, 128));
}

void BM_DescribeMask(benchmark::State& state) {
  const Mask mask = PersonMask(static_cast<int>(state.range(0)));
  const depthcap::DescriptorParams params{128, 16, state.range(1) != 0};
  for (auto _ : state) benchmark::DoNotOptimize(depthcap::DescribeMask(mask, params));
}

void BM_FourierDescriptorOnly(benchmark::State& state) {
  const auto contour = depthcap::ExtractContour(PersonMask(1), 128);
  const depthcap::DescriptorParams params{128, 16, false};
  for (auto _ : state) benchmark::DoNotOptimize(depthcap::FourierDescriptor(contour->points, params));
}

// ProjectPerson + both views' descriptors, 320x240, a person of about 6000 pixels at
// 2.9 m; range(0) = M (K = M / 8, both signs).
void BM_DescribeProjections(benchmark::State& state) {
  const depthcap::testing::BoxScene scene = depthcap::testing::RenderBoxes(depthcap::testing::BoxPerson(0, 2900, true));
  const int m = static_cast<int>(state.range(0));
  const depthcap::DescriptorParams params{m, m / 8, true};
  for (auto _ : state) {
    benchmark::DoNotOptimize(depthcap::DescribeProjections(scene.frame, scene.mask, {}, params));
  }
  state.counters["mask_pixels"] = static_cast<double>(scene.mask.count());
}

void BM_ProjectPersonOnly(benchmark::State& state) {
  const depthcap::testing::BoxScene scene = depthcap::testing::RenderBoxes(depthcap::testing::BoxPerson(0, 2900, true));
  for (auto _ : state) benchmark::DoNotOptimize(depthcap::ProjectPerson(scene.frame, scene.mask, {}));
}

}  // namespace

BENCHMARK(BM_ExtractContour)->Arg(1)->Arg(2)->ArgName("scale");  // 1 = 320x240, 2 = 640x480
BENCHMARK(BM_DescribeMask)->Args({1, 0})->Args({2, 0})->Args({1, 1})->Args({2, 1})->ArgNames({"scale", "both"});
BENCHMARK(BM_FourierDescriptorOnly);
BENCHMARK(BM_DescribeProjections)->Arg(64)->Arg(128)->ArgName("M");
BENCHMARK(BM_ProjectPersonOnly);
BENCHMARK_MAIN();
