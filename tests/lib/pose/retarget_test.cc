#include <catch2/catch.hpp>

#include "lib/pose/retarget.h"

using namespace depthcap;

TEST_CASE("retargeting translates and scales about the centroids", "[pose]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton s;
  for (size_t i = 0; i < kJointCount; ++i) s.joints[i].position = {100.0f * static_cast<float>(i), 50, 2000};
  const PersonAnchor from{{0, 0, 2000}, 1500}, to{{10, 20, 3000}, 1650};
  const Skeleton r = Retarget(s, from, to, k);
  for (size_t i = 0; i < kJointCount; ++i) {
    CHECK(r.joints[i].position.x == Approx(10 + 1.1 * 100.0 * static_cast<double>(i)));
    CHECK(r.joints[i].position.y == Approx(20 + 1.1 * 50));
    CHECK(r.joints[i].position.z == Approx(3000));
    const Point2 px = Project(k, r.joints[i].position);
    CHECK(r.joints[i].pixel.u == Approx(px.u));
  }
  // The scale is clamped; an unknown height does not scale.
  CHECK(Retarget(s, from, {{0, 0, 2000}, 6000}, k).joints[1].position.x == Approx(125));
  CHECK(Retarget(s, {{0, 0, 2000}, 0}, to, k).joints[1].position.x == Approx(110));
}

TEST_CASE("fusion moves only confident, nearby live joints", "[pose]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton a, live;
  for (size_t i = 0; i < kJointCount; ++i) {
    a.joints[i].position = {0, 0, 2000};
    live.joints[i].position = {100, 0, 2000};
    live.joints[i].confidence = 1;
  }
  live.joints[0].confidence = 0.5f;          // inferred: not used
  live.joints[1].position = {500, 0, 2000};  // too far from the match: not used
  const Skeleton f = Fuse(a, live, k, {0.5f, 200});
  CHECK(f.joints[0].position.x == 0);
  CHECK(f.joints[1].position.x == 0);
  CHECK(f.joints[2].position.x == Approx(50));
  CHECK(Fuse(a, live, k, {0, 200}).joints[2].position.x == 0);
}
