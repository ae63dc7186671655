// Time of the pose's silhouette weights (lib/pose/silhouette.h) on a drawn figure
// (arms out, legs apart) at the two Kinect resolutions, with cells of 1/160 of the
// width as the daemon makes them: the person's view, one candidate's fit, and
// RefinePose over the learned pool (LearnedPoseRecipe's top motions and nearest
// frames) with and without the weights.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "lib/pose/refine.h"
#include "lib/pose/silhouette.h"
#include "tests/support/stick_figure.h"

namespace {

using namespace depthcap;

struct Scene {
  DepthFrame frame;
  Mask mask;
  Skeleton pose;  // the figure's joints at its depth
  int step = 2;
};

Scene MakeScene(int scale) {
  const int width = 320 * scale, height = 240 * scale;
  Scene s{DepthFrame(width, height, Intrinsics::KinectV1(width, height)), Mask(width, height), {}, ViewStepFor(width)};
  const auto figure = testing::Scaled(testing::ArmsOutFigure(), static_cast<float>(scale));
  testing::DrawFigure(figure, 2500, &s.frame, &s.mask);
  for (size_t j = 0; j < kJointCount; ++j) {
    s.pose.joints[j].position = Unproject(s.frame.intrinsics, figure.joints[j].u, figure.joints[j].v, 2550);
    s.pose.joints[j].confidence = 1;
  }
  return s;
}

// Candidates first .. first + count - 1: the figure with its hands moved by up to 150 mm.
std::vector<Skeleton> Candidates(const Skeleton& pose, size_t first, size_t count) {
  std::vector<Skeleton> pool;
  for (size_t i = first; i < first + count; ++i) {
    Skeleton c = pose;
    c[Joint::kLeftHand].position.y += static_cast<float>(25 * (i % 7));
    c[Joint::kRightHand].position.x -= static_cast<float>(20 * (i % 5));
    pool.push_back(c);
  }
  return pool;
}

void BM_ViewPerson(benchmark::State& state) {
  const Scene s = MakeScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    PersonView view = ViewPerson(s.frame, s.mask, s.step);
    benchmark::DoNotOptimize(view);
  }
  state.SetLabel(std::to_string(s.frame.width) + "x" + std::to_string(s.frame.height));
}
BENCHMARK(BM_ViewPerson)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_FitSilhouette(benchmark::State& state) {
  const Scene s = MakeScene(static_cast<int>(state.range(0)));
  const PersonView view = ViewPerson(s.frame, s.mask, s.step);
  for (auto _ : state) {
    SilhouetteFit fit = FitSilhouette(s.pose, view, s.frame.intrinsics);
    benchmark::DoNotOptimize(fit);
  }
  state.SetLabel(std::to_string(s.frame.width) + "x" + std::to_string(s.frame.height));
}
BENCHMARK(BM_FitSilhouette)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// range(1): 0 without the silhouette, 1 with it.
void BM_RefinePose(benchmark::State& state) {
  const Scene s = MakeScene(static_cast<int>(state.range(0)));
  PoseRecipe recipe = LearnedPoseRecipe();
  const std::vector<Skeleton> top = Candidates(s.pose, 0, recipe.top_motions);
  const std::vector<Skeleton> near = Candidates(s.pose, recipe.top_motions, recipe.nearest_frames);
  if (!state.range(1)) recipe.silhouette.reset();
  for (auto _ : state) {
    const PersonView view = state.range(1) ? ViewPerson(s.frame, s.mask, s.step) : PersonView{};
    Skeleton out = RefinePose(top, near, &s.pose, recipe, s.frame.intrinsics, nullptr, {&view});
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(std::to_string(s.frame.width) + "x" + std::to_string(s.frame.height) +
                 (state.range(1) ? ", view + silhouette weights" : ", no silhouette"));
}
BENCHMARK(BM_RefinePose)->Args({1, 0})->Args({1, 1})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
