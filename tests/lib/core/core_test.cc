#include <catch2/catch.hpp>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"

using namespace depthcap;

TEST_CASE("Status carries code, message and context", "[core]") {
  Status s = Status::Corruption("truncated").WithContext("a.mat");
  CHECK_FALSE(s.ok());
  CHECK(s.code() == StatusCode::kCorruption);
  CHECK(s.ToString() == "corruption: a.mat: truncated");
  CHECK(Status::Ok().WithContext("x").ok());
}

TEST_CASE("Result holds a value or an error", "[core]") {
  Result<int> good = 3;
  REQUIRE(good.ok());
  CHECK(*good == 3);
  Result<int> bad = Status::NotFound("nope");
  CHECK_FALSE(bad.ok());
  CHECK(bad.status().code() == StatusCode::kNotFound);
}

TEST_CASE("Project and Unproject are inverse", "[core]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  CHECK(k.fx == 285.0);
  const Point3 p{-412.5f, 300.25f, 2675.0f};
  const Point2 q = Project(k, p);
  // The dataset's own projection: u = 160 + 285 x / z, v = 121 - 285 y / z.
  CHECK(q.u == Approx(160.0 + 285.0 * p.x / p.z));
  CHECK(q.v == Approx(121.0 - 285.0 * p.y / p.z));
  const Point3 r = Unproject(k, q.u, q.v, p.z);
  CHECK(r.x == Approx(p.x).margin(0.01));
  CHECK(r.y == Approx(p.y).margin(0.01));
}

TEST_CASE("Mask IoU", "[core]") {
  Mask a(4, 1), b(4, 1);
  CHECK(MaskIoU(a, b) == 1.0);
  a.at(0, 0) = a.at(1, 0) = 1;
  b.at(1, 0) = b.at(2, 0) = 1;
  CHECK(MaskIoU(a, b) == Approx(1.0 / 3.0));
}

TEST_CASE("Joint names round-trip", "[core]") {
  for (size_t i = 0; i < kJointCount; ++i) {
    Joint j{};
    REQUIRE(JointFromName(JointName(static_cast<Joint>(i)), &j));
    CHECK(static_cast<size_t>(j) == i);
  }
  Joint j{};
  CHECK_FALSE(JointFromName("tail", &j));
}
