#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "lib/forest/estimate.h"
#include "lib/forest/rng.h"
#include "lib/forest/shift.h"
#include "lib/forest/train.h"
#include "tests/lib/forest/synthetic_frames.h"

namespace depthcap::forest {
namespace {

using testing::RenderFrames;
using testing::SyntheticFrame;

struct Trained {
  std::vector<SyntheticFrame> frames;
  TrainingSet set;
  Forest forest;
};

// A small forest and the frames it was trained on.
const Trained& Small() {
  static const Trained t = [] {
    Trained out;
    out.frames = RenderFrames(3, 0, 31);
    for (size_t i = 0; i < out.frames.size(); ++i)
      out.set.AddFrame(out.frames[i].frame, out.frames[i].mask, out.frames[i].truth, 80, SubSeed(5, i));
    TrainOptions o;
    o.trees = 2;
    o.max_depth = 8;
    o.features = 20;
    o.min_leaf = 8;
    out.forest = *TrainForest(out.set, o);
    return out;
  }();
  return t;
}

int64_t Mm(float v) { return std::lround(v); }

TEST_CASE("the learned shift is the mean of truth minus estimate over the frames", "[forest][shift]") {
  const Trained& t = Small();
  REQUIRE(t.set.frames() == t.frames.size());
  // The oracle: the frame-and-mask estimator on every frame, truth rounded to mm.
  std::array<std::array<int64_t, 3>, kJointCount> sum{};
  std::array<int64_t, kJointCount> count{};
  for (const SyntheticFrame& f : t.frames) {
    const Result<Skeleton> s = EstimateSkeleton(t.forest, f.frame, f.mask);
    REQUIRE(s.ok());
    for (size_t j = 0; j < kJointCount; ++j) {
      if (s->joints[j].confidence <= 0) continue;
      const Point3 a = s->joints[j].position, b = f.truth.joints[j].position;
      sum[j][0] += Mm(b.x) - Mm(a.x), sum[j][1] += Mm(b.y) - Mm(a.y), sum[j][2] += Mm(b.z) - Mm(a.z);
      ++count[j];
    }
  }
  ShiftStats stats;
  size_t calls = 0;
  const Result<std::array<JointShift, kJointCount>> shift =
      LearnJointShift(t.forest, t.set, {}, 1, &stats, [&](size_t, size_t) { ++calls; });
  REQUIRE(shift.ok());
  CHECK(calls == t.frames.size());
  CHECK(stats.frames == t.frames.size());
  long moved = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    REQUIRE(count[j] > 0);
    const auto mean = [&](int axis) {
      return std::floor(static_cast<double>(sum[j][static_cast<size_t>(axis)]) / static_cast<double>(count[j]) + 0.5);
    };
    INFO("joint " << j);
    CHECK((*shift)[j].dx == mean(0));
    CHECK((*shift)[j].dy == mean(1));
    CHECK((*shift)[j].dz == mean(2));
    moved += (*shift)[j].dx != 0 || (*shift)[j].dy != 0 || (*shift)[j].dz != 0;
    CHECK(stats.error_before_mm[j] > 0);
  }
  CHECK(moved > 0);
}

TEST_CASE("the shift does not depend on the threads, and learning it again keeps it", "[forest][shift]") {
  const Trained& t = Small();
  const Result<std::array<JointShift, kJointCount>> one = LearnJointShift(t.forest, t.set, {}, 1);
  const Result<std::array<JointShift, kJointCount>> two = LearnJointShift(t.forest, t.set, {}, 2);
  REQUIRE(one.ok());
  REQUIRE(two.ok());
  CHECK(*one == *two);
  Forest shifted = t.forest;
  shifted.shift = *one;
  // Shifted, the remaining mean error rounds to 0 mm: the same shift again.
  const Result<std::array<JointShift, kJointCount>> again = LearnJointShift(shifted, t.set, {}, 2);
  REQUIRE(again.ok());
  CHECK(*again == *one);
}

TEST_CASE("the estimator moves every joint it found by the forest's shift", "[forest][shift][estimate]") {
  const Trained& t = Small();
  Forest shifted = t.forest;
  for (size_t j = 0; j < kJointCount; ++j)
    shifted.shift[j] = {static_cast<int16_t>(j), static_cast<int16_t>(-40), static_cast<int16_t>(2 * j)};
  for (size_t i = 0; i < t.frames.size(); i += 4) {
    const SyntheticFrame& f = t.frames[i];
    const Result<Skeleton> plain = EstimateSkeleton(t.forest, f.frame, f.mask);
    const Result<Skeleton> moved = EstimateSkeleton(shifted, f.frame, f.mask);
    REQUIRE(plain.ok());
    REQUIRE(moved.ok());
    for (size_t j = 0; j < kJointCount; ++j) {
      const JointState &a = plain->joints[j], &b = moved->joints[j];
      REQUIRE(a.confidence == b.confidence);
      if (a.confidence <= 0) continue;
      CHECK(b.position.x == a.position.x + static_cast<float>(j));
      CHECK(b.position.y == a.position.y - 40);
      CHECK(b.position.z == a.position.z + static_cast<float>(2 * j));
      const Point2 p = Project(f.frame.intrinsics, b.position);
      CHECK(b.pixel.u == p.u);
      CHECK(b.pixel.v == p.v);
    }
  }
}

TEST_CASE("the shift refuses an empty set and no threads", "[forest][shift]") {
  const TrainingSet empty;
  CHECK(LearnJointShift(Small().forest, empty, {}, 1).status().code() == StatusCode::kInvalidArgument);
  CHECK(LearnJointShift(Small().forest, Small().set, {}, 0).status().code() == StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace depthcap::forest
