#include <catch2/catch.hpp>

#include "lib/pose/refine.h"

using namespace depthcap;

namespace {

Skeleton At(float x, float y, float z, float confidence = 1.0f) {
  Skeleton s;
  for (JointState& j : s.joints) j.position = {x, y, z}, j.confidence = confidence;
  return s;
}

}  // namespace

TEST_CASE("skeletons average with their weights", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  const Skeleton a = At(0, 0, 2000, 1.0f), b = At(400, -80, 3000, 0.5f);
  const Skeleton m = AverageSkeletons({a, b}, {1.0f, 3.0f}, k);
  for (const JointState& j : m.joints) {
    CHECK(j.position.x == Approx(300));
    CHECK(j.position.y == Approx(-60));
    CHECK(j.position.z == Approx(2750));
    CHECK(j.confidence == Approx(0.625));
    CHECK(j.pixel.u == Approx(Project(k, j.position).u));
  }
  CHECK(AverageSkeletons({a, b}, {0.0f, 0.0f}, k).joints[3].position.x == 0);
  CHECK(AverageSkeletons({}, {}, k).joints[3].confidence == 0);
}

TEST_CASE("a robust average keeps the candidates nearest the median, per joint", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  // Four candidates, torsos at x 0, 40, 80, 120; the left hand 100 mm right of the
  // torso in three of them, 900 mm in the fourth (a stray arm).
  std::vector<Skeleton> c;
  for (int i = 0; i < 4; ++i) {
    Skeleton s = At(40.0f * static_cast<float>(i), 0, 2000);
    s[Joint::kLeftHand].position.x += i == 3 ? 900.0f : 100.0f;
    c.push_back(s);
  }
  const Skeleton mean = AverageSkeletons(c, std::vector<float>(4, 1.0f), k);
  const Skeleton all = RobustAverageSkeletons(c, 1.0f, k);  // keep all: the plain mean
  for (size_t j = 0; j < kJointCount; ++j) {
    CHECK(all.joints[j].position.x == Approx(mean.joints[j].position.x));
    CHECK(all.joints[j].position.z == Approx(mean.joints[j].position.z));
  }
  CHECK(mean[Joint::kLeftHand].position.x == Approx(60 + 300));
  const Skeleton robust = RobustAverageSkeletons(c, 0.75f, k);  // 3 of 4 kept
  CHECK(robust[Joint::kTorso].position.x == Approx(60));          // the mean torso
  CHECK(robust[Joint::kLeftHand].position.x == Approx(60 + 100));  // the stray arm dropped
  CHECK(robust[Joint::kHead].position.x == Approx(60));
  CHECK(robust[Joint::kLeftHand].pixel.u == Approx(Project(k, robust[Joint::kLeftHand].position).u));
  CHECK(RobustAverageSkeletons(c, 0.0f, k)[Joint::kLeftHand].position.x == Approx(160));  // one kept
  CHECK(RobustAverageSkeletons({}, 0.5f, k).joints[3].confidence == 0);
  PoseRecipe r;
  r.top_motions = 4;
  r.keep_share = 0.75f;
  CHECK(RefinePose(c, {}, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(160));
}

TEST_CASE("an unsure pool (large spread) is averaged wider", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  // Two top motions whose left hands disagree by 400 mm, two nearest frames that agree.
  Skeleton a = At(0, 0, 2000), b = At(0, 0, 2000);
  a[Joint::kLeftHand].position.x = 200;
  b[Joint::kLeftHand].position.x = -200;
  const std::vector<Skeleton> top{a, b}, near{At(0, 0, 2000), At(0, 0, 2000)};
  // Each hand 200 mm off the mean; the other 13 non-torso joints 0: 200 / 14.
  CHECK(PoseSpread(top) == Approx(200.0 / 14));
  CHECK(PoseSpread(near) == Approx(0));
  CHECK(PoseSpread({a}) == 0);
  // Root-relative: the same pose shifted is no spread.
  CHECK(PoseSpread({At(0, 0, 2000), At(500, 0, 2000)}) == Approx(0));
  PoseRecipe r;
  r.top_motions = 1;
  r.wide_top_motions = 2;
  r.wide_nearest_frames = 2;
  r.widen_above_mm = 10;  // a pool of one never widens (spread 0)
  CHECK(RefinePose(top, near, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(200));
  r.top_motions = 2;  // spread 14.3 > 10: the four are averaged
  CHECK(RefinePose(top, near, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(0));
  r.top_motions = 1;
  r.nearest_frames = 1;  // {a, flat}: spread 100 / 14 = 7.1 <= 10: not widened
  CHECK(RefinePose(top, near, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(100));
  r.widen_above_mm = 5;  // 7.1 > 5: widened
  CHECK(RefinePose(top, near, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(0));
}

TEST_CASE("a calibration scales and shifts the joints about the torso", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton s = At(100, 0, 2000);
  s[Joint::kLeftHand].position = {400, -100, 2100};  // (300, -100, 100) from the torso
  PoseCalibration c;
  CHECK(CalibrateRootRelative(s, c, k)[Joint::kLeftHand].position.x == Approx(400));  // identity
  c.scale[static_cast<size_t>(Joint::kLeftHand)] = 1.5f;
  c.offset[static_cast<size_t>(Joint::kLeftHand)] = {-20, 10, 0};
  c.scale[static_cast<size_t>(Joint::kTorso)] = 3.0f;  // the torso is never moved
  c.offset[static_cast<size_t>(Joint::kTorso)] = {99, 99, 99};
  const Skeleton out = CalibrateRootRelative(s, c, k);
  CHECK(out[Joint::kLeftHand].position.x == Approx(100 + 450 - 20));
  CHECK(out[Joint::kLeftHand].position.y == Approx(-150 + 10));
  CHECK(out[Joint::kLeftHand].position.z == Approx(2000 + 150));
  CHECK(out[Joint::kLeftHand].pixel.u == Approx(Project(k, out[Joint::kLeftHand].position).u));
  CHECK(out[Joint::kTorso].position.x == Approx(100));
  CHECK(out[Joint::kHead].position.x == Approx(100));
  PoseRecipe r;
  r.calibrate = true;
  r.calibration = c;
  CHECK(RefinePose({s}, {}, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(530));
}

TEST_CASE("nearest frames can be weighted by their feature distance", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  // d = 0 and 1: raw weights 1 and 1/2, scaled to mean 1: 4/3 and 2/3.
  const std::vector<float> w = NearnessWeights({0, 1}, 1.0f);
  REQUIRE(w.size() == 2);
  CHECK(w[0] == Approx(4.0 / 3));
  CHECK(w[1] == Approx(2.0 / 3));
  CHECK(NearnessWeights({5, 900}, 0.0f) == std::vector<float>{1.0f, 1.0f});
  CHECK(NearnessWeights({}, 1.0f).empty());
  const std::vector<Skeleton> top{At(0, 0, 2000)}, near{At(300, 0, 2000), At(600, 0, 2000)};
  const std::vector<uint64_t> dist{0, 1};
  PoseRecipe r;
  r.nearest_frames = 2;
  CHECK(RefinePose(top, near, nullptr, r, k, &dist).joints[0].position.x == Approx(300));  // power 0: equal
  r.nearness_power = 1.0f;
  CHECK(RefinePose(top, near, nullptr, r, k).joints[0].position.x == Approx(300));  // no distances: equal
  // Weights 1 (the top motion), 4/3, 2/3: (0 + 400 + 400) / 3.
  CHECK(RefinePose(top, near, nullptr, r, k, &dist).joints[0].position.x == Approx(800.0 / 3));
}

TEST_CASE("root-relative fusion moves trusted live joints, keeps the rest", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton r = At(0, 0, 2000), live = At(1000, 0, 2000);
  live[Joint::kTorso].position = {1000, 0, 2000};
  live[Joint::kLeftHand].position = {1100, 0, 2000};   // 100 mm right of its torso
  live[Joint::kRightHand].position = {1500, 0, 2000};  // 500 mm: beyond the gap
  live[Joint::kHead].position = {1000, 100, 2000};
  live[Joint::kHead].confidence = 0;                   // not found
  live[Joint::kLeftFoot].position = {1000, -100, 2000};
  live[Joint::kLeftFoot].confidence = 0.5f;            // inferred
  JointFusion f;
  f.measured.fill(AxisWeights::All(0.5f));
  f.inferred.fill(AxisWeights::All(1.0f));
  f.measured[static_cast<size_t>(Joint::kTorso)] = {};  // the root stays the retrieved one
  f.max_gap_mm = 250;
  Skeleton out = FuseRootRelative(r, live, f, k);
  CHECK(out[Joint::kTorso].position.x == Approx(0));
  CHECK(out[Joint::kLeftHand].position.x == Approx(50));  // half way, relative to the root
  CHECK(out[Joint::kRightHand].position.x == Approx(0));  // a wrong live joint is not used
  CHECK(out[Joint::kHead].position.y == Approx(0));
  CHECK(out[Joint::kLeftFoot].position.y == Approx(-100));
  // Trusting the live root moves the whole skeleton with it, relative offsets kept.
  f.measured[static_cast<size_t>(Joint::kTorso)] = AxisWeights::All(1.0f);
  out = FuseRootRelative(r, live, f, k);
  CHECK(out[Joint::kTorso].position.x == Approx(1000));
  CHECK(out[Joint::kLeftHand].position.x == Approx(1050));
  CHECK(out[Joint::kHead].position.x == Approx(1000));
  // Each axis by its own weight: x trusted fully, y not at all, z half.
  live[Joint::kLeftHand].position = {1100, 60, 2080};
  f.measured[static_cast<size_t>(Joint::kTorso)] = {};
  f.measured[static_cast<size_t>(Joint::kLeftHand)] = {1.0f, 0.0f, 0.5f};
  out = FuseRootRelative(r, live, f, k);
  CHECK(out[Joint::kLeftHand].position.x == Approx(100));
  CHECK(out[Joint::kLeftHand].position.y == Approx(0));
  CHECK(out[Joint::kLeftHand].position.z == Approx(2040));
}

TEST_CASE("the smoother blends each frame with the previous output", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  PoseSmoother s(0.25f);
  CHECK(s.Push(At(100, 0, 2000), k).joints[0].position.x == Approx(100));
  CHECK(s.Push(At(500, 0, 2000), k).joints[0].position.x == Approx(200));
  CHECK(s.Push(At(200, 0, 2000), k).joints[0].position.x == Approx(200));
  s.Reset();
  CHECK(s.Push(At(-40, 0, 2000), k).joints[0].position.x == Approx(-40));
  PoseSmoother ext(1.0f, 0.5f);  // hands and feet smoothed, the rest passed
  ext.Push(At(100, 0, 2000), k);
  const Skeleton second = ext.Push(At(300, 0, 2000), k);
  CHECK(second[Joint::kLeftHand].position.x == Approx(200));
  CHECK(second[Joint::kRightFoot].position.x == Approx(200));
  CHECK(second[Joint::kLeftElbow].position.x == Approx(300));
  CHECK(second[Joint::kHead].position.x == Approx(300));
  PoseSmoother same(0.25f, 0.0f);  // extremity alpha <= 0: the common alpha
  same.Push(At(100, 0, 2000), k);
  CHECK(same.Push(At(500, 0, 2000), k)[Joint::kLeftHand].position.x == Approx(200));
  PoseSmoother none(1.0f);
  none.Push(At(100, 0, 2000), k);
  CHECK(none.Push(At(500, 0, 2000), k).joints[0].position.x == Approx(500));
}

TEST_CASE("the smoother's alpha is per reference interval when pushed with capture times", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  PoseSmoother at_rate(0.5f), faster(0.5f), untimed(0.5f);
  at_rate.SetReferenceRate(15), faster.SetReferenceRate(15);
  constexpr int64_t kInterval15 = 1000000 / 15, kInterval30 = 1000000 / 30;
  at_rate.Push(At(0, 0, 2000), k, 1000);
  faster.Push(At(0, 0, 2000), k, 1000);
  // One 15 fps interval: alpha itself.
  CHECK(at_rate.Push(At(400, 0, 2000), k, 1000 + kInterval15).joints[0].position.x == Approx(200));
  // Two 30 fps frames span the same time and blend as much: 1 - 0.5^(1/2) each.
  faster.Push(At(400, 0, 2000), k, 1000 + kInterval30);
  const float x = faster.Push(At(400, 0, 2000), k, 1000 + 2 * kInterval30).joints[0].position.x;
  CHECK(x == Approx(200).margin(0.5));
  // A time that does not advance counts one interval; without a rate, every push is one.
  CHECK(at_rate.Push(At(400, 0, 2000), k, 1000 + kInterval15).joints[0].position.x == Approx(300));
  untimed.Push(At(0, 0, 2000), k, 0);
  CHECK(untimed.Push(At(400, 0, 2000), k, 5000000).joints[0].position.x == Approx(200));
}

TEST_CASE("a refined pose is the mean of the top motions and nearest frames, then fused", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  const std::vector<Skeleton> top{At(0, 0, 2000), At(300, 0, 2000), At(900, 0, 2000)};
  const std::vector<Skeleton> near{At(600, 0, 2000), At(5000, 0, 2000)};
  PoseRecipe r;
  CHECK(RefinePose(top, near, nullptr, r, k).joints[0].position.x == Approx(0));  // the best only
  r.top_motions = 2;
  r.nearest_frames = 1;
  CHECK(RefinePose(top, near, nullptr, r, k).joints[0].position.x == Approx(300));  // (0 + 300 + 600) / 3
  r.top_motions = 10;  // more than there are: all of them
  r.nearest_frames = 0;
  CHECK(RefinePose(top, near, nullptr, r, k).joints[0].position.x == Approx(400));
  Skeleton live = At(0, 0, 2000);
  live[Joint::kLeftHand].position = {100, 0, 2000};
  r.fuse = true;
  r.fusion.measured.fill(AxisWeights::All(1.0f));
  r.fusion.measured[static_cast<size_t>(Joint::kTorso)] = {};
  r.fusion.max_gap_mm = 1000;
  const Skeleton out = RefinePose(top, near, &live, r, k);
  CHECK(out[Joint::kLeftHand].position.x == Approx(500));  // the root at 400, plus the live 100
  CHECK(RefinePose(top, near, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(400));  // no live: unfused
  CHECK(LearnedPoseRecipe().fuse);
}

TEST_CASE("the differential live skeleton adds the live skeleton's difference from the candidates'", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton average = At(0, 0, 2500), live = At(50, 0, 2500), candidates = At(0, 0, 2500);
  average[Joint::kLeftHand].position = {300, 100, 2500};   // averaged output: hand 300 mm out
  candidates[Joint::kLeftHand].position = {400, 0, 2500};  // the candidates' morphological hands: 400 out
  live[Joint::kLeftHand].position = {50 + 460, 30, 2440};  // the live one: 460 out, 30 up, 60 nearer
  live[Joint::kHead].confidence = 0;                       // not found live
  const Skeleton d = DifferentialLive(average, live, candidates, k);
  // torso: average's plus the live torso's offset from the candidates' (50 mm in x).
  CHECK(d[Joint::kTorso].position.x == Approx(50));
  // hand: torso + the average's offset + (live offset - candidates' offset) = 50 + 300 + 60.
  CHECK(d[Joint::kLeftHand].position.x == Approx(410));
  CHECK(d[Joint::kLeftHand].position.y == Approx(130));
  CHECK(d[Joint::kLeftHand].position.z == Approx(2440));
  CHECK(d[Joint::kLeftHand].pixel.u == Approx(Project(k, d[Joint::kLeftHand].position).u));
  // a joint the live skeleton lacks keeps no confidence; the others keep the live one's.
  CHECK(d[Joint::kHead].confidence == 0);
  CHECK(d[Joint::kLeftHand].confidence == 1);
  // the same skeletons everywhere: the average itself.
  const Skeleton same = DifferentialLive(average, candidates, candidates, k);
  for (size_t j = 0; j < kJointCount; ++j) CHECK(same.joints[j].position.x == Approx(average.joints[j].position.x));
}
