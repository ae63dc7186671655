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
  f.measured.fill(0.5f);
  f.inferred.fill(1.0f);
  f.measured[static_cast<size_t>(Joint::kTorso)] = 0;  // the root stays the retrieved one
  f.max_gap_mm = 250;
  Skeleton out = FuseRootRelative(r, live, f, k);
  CHECK(out[Joint::kTorso].position.x == Approx(0));
  CHECK(out[Joint::kLeftHand].position.x == Approx(50));  // half way, relative to the root
  CHECK(out[Joint::kRightHand].position.x == Approx(0));  // a wrong live joint is not used
  CHECK(out[Joint::kHead].position.y == Approx(0));
  CHECK(out[Joint::kLeftFoot].position.y == Approx(-100));
  // Trusting the live root moves the whole skeleton with it, relative offsets kept.
  f.measured[static_cast<size_t>(Joint::kTorso)] = 1;
  out = FuseRootRelative(r, live, f, k);
  CHECK(out[Joint::kTorso].position.x == Approx(1000));
  CHECK(out[Joint::kLeftHand].position.x == Approx(1050));
  CHECK(out[Joint::kHead].position.x == Approx(1000));
}

TEST_CASE("the smoother blends each frame with the previous output", "[pose][refine]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  PoseSmoother s(0.25f);
  CHECK(s.Push(At(100, 0, 2000), k).joints[0].position.x == Approx(100));
  CHECK(s.Push(At(500, 0, 2000), k).joints[0].position.x == Approx(200));
  CHECK(s.Push(At(200, 0, 2000), k).joints[0].position.x == Approx(200));
  s.Reset();
  CHECK(s.Push(At(-40, 0, 2000), k).joints[0].position.x == Approx(-40));
  PoseSmoother none(1.0f);
  none.Push(At(100, 0, 2000), k);
  CHECK(none.Push(At(500, 0, 2000), k).joints[0].position.x == Approx(500));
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
  r.fusion.measured.fill(1.0f);
  r.fusion.measured[static_cast<size_t>(Joint::kTorso)] = 0;
  r.fusion.max_gap_mm = 1000;
  const Skeleton out = RefinePose(top, near, &live, r, k);
  CHECK(out[Joint::kLeftHand].position.x == Approx(500));  // the root at 400, plus the live 100
  CHECK(RefinePose(top, near, nullptr, r, k)[Joint::kLeftHand].position.x == Approx(400));  // no live: unfused
  CHECK(LearnedPoseRecipe().fuse);
}
