#include <catch2/catch.hpp>

#include <algorithm>

#include "lib/performer/body.h"
#include "lib/performer/shapes.h"
#include "lib/performer/vec3.h"

namespace depthcap {
namespace {

double Distance(const Pose& p, Joint a, Joint b) { return Length(ToVec3(p[a]) - ToVec3(p[b])); }

double HighestPoint(const BodySolids& s) {
  double top = -1e9;
  for (const Capsule& c : s.capsules) top = std::max({top, c.a.y + c.radius, c.b.y + c.radius});
  for (const Ellipsoid& e : s.ellipsoids) {
    // Extent of an ellipsoid along y: sqrt(sum (semi_i * axis_i.y)^2).
    double h2 = 0;
    for (int i = 0; i < 3; ++i) h2 += (e.semi[i] * e.axis[i].y) * (e.semi[i] * e.axis[i].y);
    top = std::max(top, e.center.y + std::sqrt(h2));
  }
  return top;
}

TEST_CASE("rest pose is as tall as the BodyShape says and stands on the floor", "[performer][body]") {
  for (double h : {1500.0, 1750.0, 1950.0}) {
    BodyShape shape;
    shape.height_mm = h;
    const Pose p = PoseFromAngles(shape, RestAngles());
    const BodySolids s = SolidsOf(shape, p, {0, 1, 0}, {0, 0, 1});
    CHECK(HighestPoint(s) == Approx(h).margin(1.0));
    CHECK(std::min(p[Joint::kLeftFoot].y, p[Joint::kRightFoot].y) ==
          Approx(DimensionsOf(shape).ankle_height).margin(0.5));
    CHECK(p[Joint::kRightHand].x > 0);  // body frame: x is the person's right
    CHECK(p[Joint::kLeftHand].x < 0);
  }
}

TEST_CASE("shoulder width and girth are honoured", "[performer][body]") {
  BodyShape shape;
  shape.shoulder_width_mm = 420;
  const Pose p = PoseFromAngles(shape, RestAngles());
  CHECK(Distance(p, Joint::kLeftShoulder, Joint::kRightShoulder) == Approx(420).margin(0.5));
  BodyShape wide = shape;
  wide.girth = 1.4;
  CHECK(DimensionsOf(wide).thigh_radius == Approx(DimensionsOf(shape).thigh_radius * 1.4));
}

TEST_CASE("a raised arm points up and a flexed one forward", "[performer][body]") {
  BodyShape shape;
  PoseAngles a = RestAngles();
  a.right_arm = {0, 180, 0, 180};
  a.left_arm = {90, 0, 90, 0};
  const Pose p = PoseFromAngles(shape, a);
  CHECK(p[Joint::kRightHand].y > p[Joint::kHead].y);
  const BodyDimensions d = DimensionsOf(shape);
  CHECK(p[Joint::kLeftHand].z - p[Joint::kLeftShoulder].z == Approx(d.upper_arm + d.forearm).margin(1));
}

}  // namespace
}  // namespace depthcap
