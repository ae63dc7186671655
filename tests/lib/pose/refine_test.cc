#include <catch2/catch.hpp>

#include <limits>

#include "lib/pose/refine.h"

using namespace depthcap;

namespace {

Skeleton At(float x, float y, float z, float confidence = 1.0f) {
  Skeleton s;
  for (JointState& j : s.joints) j.position = {x, y, z}, j.confidence = confidence;
  return s;
}

// The smoother of a recipe that smooths with `alpha` (at the default reference rate).
PoseSmoother SmootherOf(float alpha) {
  PoseRecipe r;
  r.smooth_alpha = alpha;
  return PoseSmoother(r);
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
  live[Joint::kHead].confidence = 0;  // not found
  live[Joint::kLeftFoot].position = {1000, -100, 2000};
  live[Joint::kLeftFoot].confidence = 0.5f;  // inferred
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
  PoseSmoother s = SmootherOf(0.25f);
  CHECK(s.Push(At(100, 0, 2000), k).joints[0].position.x == Approx(100));
  CHECK(s.Push(At(500, 0, 2000), k).joints[0].position.x == Approx(200));
  CHECK(s.Push(At(200, 0, 2000), k).joints[0].position.x == Approx(200));
  s.Reset();
  CHECK(s.Push(At(-40, 0, 2000), k).joints[0].position.x == Approx(-40));
  std::array<float, kJointCount> alpha{};
  alpha.fill(1.0f);
  alpha[static_cast<size_t>(Joint::kLeftHand)] = alpha[static_cast<size_t>(Joint::kRightFoot)] = 0.5f;
  PoseSmoother per_joint(alpha, 0);  // hands and feet smoothed, the rest passed
  per_joint.Push(At(100, 0, 2000), k);
  const Skeleton second = per_joint.Push(At(300, 0, 2000), k);
  CHECK(second[Joint::kLeftHand].position.x == Approx(200));
  CHECK(second[Joint::kRightFoot].position.x == Approx(200));
  CHECK(second[Joint::kLeftElbow].position.x == Approx(300));
  CHECK(second[Joint::kHead].position.x == Approx(300));
  // Alpha 1 (the default recipe) passes every frame as it is, pixels included.
  PoseSmoother none{PoseRecipe{}};
  Skeleton first = At(100, 0, 2000), next = At(500, 0, 0);
  next.joints[0].pixel = {7, 9};
  none.Push(first, k);
  const Skeleton passed = none.Push(next, k, 1000);
  CHECK(passed.joints[0].position.x == 500);
  CHECK(passed.joints[0].pixel.u == 7);
}

TEST_CASE("the smoother's alpha is per reference interval when pushed with capture times", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  PoseRecipe r;
  r.smooth_alpha = 0.5f;
  r.smooth_reference_hz = 15;
  std::array<float, kJointCount> half{};
  half.fill(0.5f);
  PoseSmoother at_rate(r), faster(r), untimed(half, 0);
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
  r.top_motions = 10;                                                               // more than there are: all of them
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

TEST_CASE("live offsets: the mean root-relative offset of the live joints from the reference's", "[pose][refine]") {
  const size_t head = static_cast<size_t>(Joint::kHead), hand = static_cast<size_t>(Joint::kLeftHand),
               torso = static_cast<size_t>(Joint::kTorso);
  LiveOffsets bias;
  CHECK(bias.pairs() == 0);
  CHECK(bias.Mean()[head].z == 0);
  // The live skeleton stands 500 mm to the side: root-relative, only the joints differ.
  Skeleton reference = At(0, 0, 2500), live = At(500, 0, 2500);
  live.joints[head].position.z += 150;  // 150 mm deeper than the reference's head
  live.joints[hand].position.y += 40;
  bias.Add(live, reference);
  live.joints[head].position.z += 50;  // the second pair: 200 mm deeper
  live.joints[hand].confidence = 0;    // not found: not counted
  bias.Add(live, reference);
  Skeleton no_root = reference;
  no_root.joints[torso].confidence = 0;  // a reference without its torso says nothing
  bias.Add(live, no_root);
  CHECK(bias.pairs() == 2);
  const auto mean = bias.Mean();
  CHECK(mean[head].z == Approx(175));
  CHECK(mean[head].x == Approx(0).margin(1e-3));
  CHECK(mean[hand].y == Approx(40));  // from the first pair alone
  CHECK(mean[torso].x == 0);
  CHECK(mean[torso].z == 0);
}

TEST_CASE("live offsets: the median is what the frames share, not what a wrong joint throws far", "[pose][refine]") {
  const size_t head = static_cast<size_t>(Joint::kHead), foot = static_cast<size_t>(Joint::kLeftFoot);
  LiveOffsets offsets;
  const Skeleton reference = At(0, 0, 2500);
  for (float dz : {100.0f, 104.0f, 900.0f, 102.0f}) {  // one frame's head placed far off
    Skeleton live = reference;
    live.joints[head].position.z += dz;
    live.joints[foot].position.y -= 5000;  // beyond the median's range: counted at its bound
    offsets.Add(live, reference);
  }
  CHECK(offsets.pairs() == 4);
  CHECK(offsets.Mean()[head].z == Approx(301.5));
  CHECK(offsets.Median()[head].z == 102);  // the lower median of an even count
  CHECK(offsets.Median()[head].x == 0);
  CHECK(offsets.Median()[foot].y == -LiveOffsets::kMedianRangeMm);
  CHECK(offsets.Mean()[foot].y == Approx(-5000));
  CHECK(LiveOffsets().Median()[head].z == 0);
  // A damaged position (not finite) is left out, not binned.
  Skeleton damaged = reference;
  damaged.joints[head].position.z = std::numeric_limits<float>::quiet_NaN();
  damaged.joints[foot].position.x = std::numeric_limits<float>::infinity();
  offsets.Add(damaged, reference);
  offsets.Add(reference, damaged);
  CHECK(offsets.Median()[head].z == 102);
  CHECK(offsets.Mean()[head].z == Approx(301.5));
  CHECK(offsets.Mean()[foot].y == Approx(-5000));
}

TEST_CASE("the trunk's offsets tell another definition of the joints from a pose's mistakes", "[pose][refine]") {
  std::array<Point3, kJointCount> offsets{};
  CHECK_FALSE(DefinesJointsOtherwise(offsets));
  offsets[static_cast<size_t>(Joint::kLeftHand)] = {0, 300, 0};  // a hand placed hanging: a mistake
  offsets[static_cast<size_t>(Joint::kRightFoot)] = {0, 0, 200};
  CHECK_FALSE(DefinesJointsOtherwise(offsets));
  offsets[static_cast<size_t>(Joint::kNeck)] = {30, 0, 30};  // 42 mm
  CHECK_FALSE(DefinesJointsOtherwise(offsets));
  offsets[static_cast<size_t>(Joint::kNeck)] = {0, 0, kOtherDefinitionMm + 1};
  CHECK(DefinesJointsOtherwise(offsets));
  offsets[static_cast<size_t>(Joint::kNeck)] = {};
  offsets[static_cast<size_t>(Joint::kRightHip)] = {-40, -40, 0};  // 57 mm
  CHECK(DefinesJointsOtherwise(offsets));
  CHECK(DatabaseLiveBias(offsets)[static_cast<size_t>(Joint::kLeftHand)].y == 300);
  offsets[static_cast<size_t>(Joint::kRightHip)] = {};
  CHECK(DatabaseLiveBias(offsets)[static_cast<size_t>(Joint::kLeftHand)].y == 0);  // mistakes are not removed
}
