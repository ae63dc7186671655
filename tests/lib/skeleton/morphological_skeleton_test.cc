#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "lib/core/skeleton.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "tests/support/stick_figure.h"

using namespace depthcap;
using depthcap::testing::ArmsOutFigure;
using depthcap::testing::StickFigure;

namespace {

constexpr float kDepthMm = 2500;

struct Drawn {
  DepthFrame frame;
  Mask mask;
};

Drawn Draw(const StickFigure& f, int width = 320, int height = 240) {
  Drawn d{DepthFrame(width, height, Intrinsics::KinectV1(width, height)), Mask(width, height)};
  DrawFigure(f, kDepthMm, &d.frame, &d.mask);
  return d;
}

float PixelError(const Skeleton& s, const StickFigure& f, Joint j) {
  return std::hypot(s[j].pixel.u - f[j].u, s[j].pixel.v - f[j].v);
}

// Every listed joint is found (confidence > 0) within `tolerance_px` of the truth.
void RequireNear(const Skeleton& s, const StickFigure& f, std::initializer_list<Joint> joints, float tolerance_px) {
  for (Joint j : joints) {
    INFO(std::string(JointName(j)) << " at (" << s[j].pixel.u << ", " << s[j].pixel.v << "), truth (" << f[j].u << ", "
                                   << f[j].v << ")");
    CHECK(s[j].confidence > 0.0f);
    CHECK(PixelError(s, f, j) <= tolerance_px);
  }
}

constexpr std::initializer_list<Joint> kTrunk = {Joint::kHead,         Joint::kNeck,          Joint::kTorso,
                                                 Joint::kLeftShoulder, Joint::kRightShoulder, Joint::kLeftHip,
                                                 Joint::kRightHip};
constexpr std::initializer_list<Joint> kLegs = {Joint::kLeftKnee, Joint::kRightKnee, Joint::kLeftFoot,
                                                Joint::kRightFoot};
constexpr std::initializer_list<Joint> kArms = {Joint::kLeftElbow, Joint::kRightElbow, Joint::kLeftHand,
                                                Joint::kRightHand};

// Tolerances, pixels at 320x240 (the torso is 50 px wide, limbs 10-14 px thick): the
// trunk's joints sit inside a block whose corners the opening rounds; hands and feet
// are found at the limb's tip, a limb radius beyond the drawn end point.
constexpr float kTrunkTolerance = 9;
constexpr float kLimbTolerance = 9;

}  // namespace

TEST_CASE("arms out and legs apart: every joint near the drawn one", "[skeleton]") {
  const StickFigure f = ArmsOutFigure();
  const Drawn d = Draw(f);
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  RequireNear(*s, f, kTrunk, kTrunkTolerance);
  RequireNear(*s, f, kArms, kLimbTolerance);
  RequireNear(*s, f, kLegs, kLimbTolerance);
}

TEST_CASE("the hand on the image's right is the right hand at larger X", "[skeleton]") {
  const Drawn d = Draw(ArmsOutFigure());
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  CHECK((*s)[Joint::kRightHand].pixel.u > (*s)[Joint::kTorso].pixel.u);
  CHECK((*s)[Joint::kRightHand].position.x > (*s)[Joint::kLeftHand].position.x);
  CHECK((*s)[Joint::kHead].position.y > (*s)[Joint::kLeftFoot].position.y);
}

TEST_CASE("joints are lifted to 3D at the body's depth", "[skeleton]") {
  const Drawn d = Draw(ArmsOutFigure());
  SkeletonOptions options;
  options.joint_depth_offset_mm = 40;
  options.tuning.torso_depth_offset_mm = 0;
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask, options);
  REQUIRE(s.ok());
  for (const JointState& j : s->joints) {
    CHECK(j.position.z == Approx(kDepthMm + 40));
    const Point3 expected = Unproject(d.frame.intrinsics, j.pixel.u, j.pixel.v, kDepthMm + 40);
    CHECK(j.position.x == Approx(expected.x));
    CHECK(j.position.y == Approx(expected.y));
  }
}

TEST_CASE("arms raised above the shoulders", "[skeleton]") {
  StickFigure f = ArmsOutFigure();
  f[Joint::kLeftElbow] = {132, 38};
  f[Joint::kLeftHand] = {126, 10};
  f[Joint::kRightElbow] = {188, 38};
  f[Joint::kRightHand] = {194, 10};
  const Drawn d = Draw(f);
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  RequireNear(*s, f, kTrunk, kTrunkTolerance);
  RequireNear(*s, f, {Joint::kLeftHand, Joint::kRightHand, Joint::kLeftElbow, Joint::kRightElbow}, kLimbTolerance);
}

TEST_CASE("arms hanging beside the body", "[skeleton]") {
  StickFigure f = ArmsOutFigure();
  f[Joint::kLeftShoulder] = {132, 66};
  f[Joint::kRightShoulder] = {188, 66};
  f[Joint::kLeftElbow] = {124, 96};
  f[Joint::kLeftHand] = {120, 126};
  f[Joint::kRightElbow] = {196, 96};
  f[Joint::kRightHand] = {200, 126};
  const Drawn d = Draw(f);
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  RequireNear(*s, f, {Joint::kLeftHand, Joint::kRightHand}, kLimbTolerance);
  RequireNear(*s, f, {Joint::kLeftElbow, Joint::kRightElbow}, 12);
  RequireNear(*s, f, kLegs, kLimbTolerance);
}

TEST_CASE("a bent arm: the elbow is the bend", "[skeleton]") {
  StickFigure f = ArmsOutFigure();
  f[Joint::kRightElbow] = {218, 70};
  f[Joint::kRightHand] = {222, 30};
  const Drawn d = Draw(f);
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  RequireNear(*s, f, {Joint::kRightElbow, Joint::kRightHand}, kLimbTolerance);
  CHECK((*s)[Joint::kRightElbow].confidence == 1.0f);
  CHECK((*s)[Joint::kLeftElbow].confidence < 1.0f);  // straight: inferred midpoint
}

TEST_CASE("640x480: the same figure twice the size", "[skeleton]") {
  const StickFigure f = testing::Scaled(ArmsOutFigure(), 2);
  const Drawn d = Draw(f, 640, 480);
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  RequireNear(*s, f, kTrunk, 2 * kTrunkTolerance);
  RequireNear(*s, f, kArms, 2 * kLimbTolerance);
  RequireNear(*s, f, kLegs, 2 * kLimbTolerance);
}

TEST_CASE("degenerate masks give NotFound or a low-confidence skeleton and never crash", "[skeleton]") {
  DepthFrame frame(320, 240, Intrinsics::KinectV1(320, 240));
  Mask mask(320, 240);
  SECTION("empty") { CHECK(MorphologicalSkeleton(frame, mask).status().code() == StatusCode::kNotFound); }
  SECTION("one pixel then a tiny blob") {
    mask.at(10, 10) = 1;
    CHECK(MorphologicalSkeleton(frame, mask).status().code() == StatusCode::kNotFound);
    for (int v = 0; v < 8; ++v)
      for (int u = 0; u < 8; ++u) mask.at(100 + u, 100 + v) = 1;
    CHECK(MorphologicalSkeleton(frame, mask).status().code() == StatusCode::kNotFound);
  }
  SECTION("a blob with no limbs without then with depth") {
    for (int v = 60; v < 160; ++v)
      for (int u = 120; u < 200; ++u) mask.at(u, v) = 1;
    CHECK(MorphologicalSkeleton(frame, mask).status().code() == StatusCode::kNotFound);  // no depth
    for (int v = 60; v < 160; ++v)
      for (int u = 120; u < 200; ++u) frame.at(u, v) = 2000;
    const Result<Skeleton> s = MorphologicalSkeleton(frame, mask);
    REQUIRE(s.ok());
    CHECK((*s)[Joint::kLeftHand].confidence < 0.5f);
    CHECK((*s)[Joint::kRightFoot].confidence < 0.5f);
  }
  SECTION("the whole image then a one-pixel line") {
    std::fill(mask.data.begin(), mask.data.end(), 1);
    std::fill(frame.depth_mm.begin(), frame.depth_mm.end(), 1500);
    CHECK(MorphologicalSkeleton(frame, mask).ok());
    std::fill(mask.data.begin(), mask.data.end(), 0);
    for (int u = 0; u < 320; ++u) mask.at(u, 120) = 1;
    CHECK_FALSE(MorphologicalSkeleton(frame, mask).ok());
  }
  SECTION("a mask of another size") {
    CHECK(MorphologicalSkeleton(frame, Mask(640, 480)).status().code() == StatusCode::kInvalidArgument);
    CHECK(MorphologicalSkeleton(DepthFrame(), Mask()).status().code() == StatusCode::kInvalidArgument);
  }
}

namespace {

// The figure with both arms folded into the torso (the silhouette shows no arm).
Drawn ArmsUnseen() {
  StickFigure f = ArmsOutFigure();
  for (Joint j : {Joint::kLeftElbow, Joint::kLeftHand}) f[j] = f[Joint::kLeftShoulder];
  for (Joint j : {Joint::kRightElbow, Joint::kRightHand}) f[j] = f[Joint::kRightShoulder];
  return Draw(f);
}

// A fist held `nearer_mm` in front of the body at `at`: a disc of radius 6 px whose
// depth grows 10 mm per pixel from its centre (so the centre is nearest).
void FistAt(Point2 at, float nearer_mm, Drawn* d) {
  for (int v = 0; v < d->frame.height; ++v) {
    for (int u = 0; u < d->frame.width; ++u) {
      const float r = std::hypot(static_cast<float>(u) - at.u, static_cast<float>(v) - at.v);
      if (r > 6 || d->mask.at(u, v) == 0) continue;
      d->frame.at(u, v) = static_cast<uint16_t>(kDepthMm - nearer_mm + 10 * r);
    }
  }
}

float Away(const Skeleton& s, Joint j, Point2 p) { return std::hypot(s[j].pixel.u - p.u, s[j].pixel.v - p.v); }

}  // namespace

TEST_CASE("a hand held in front of the body is found by its depth", "[skeleton]") {
  const Point2 right_of_centre{172, 88};
  Drawn d = ArmsUnseen();
  FistAt(right_of_centre, 450, &d);
  Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  CHECK((*s)[Joint::kRightHand].confidence == 1.0f);
  CHECK(Away(*s, Joint::kRightHand, right_of_centre) <= 1.5f);
  CHECK((*s)[Joint::kRightHand].position.z == Approx(kDepthMm - 450).margin(30));  // a 5x5 window's median
  // The elbow halfway between the shoulder and the hand in 3D, in front of the body.
  const float shoulder_z = (*s)[Joint::kRightShoulder].position.z, hand_z = (*s)[Joint::kRightHand].position.z;
  CHECK((*s)[Joint::kRightElbow].position.z == Approx((shoulder_z + hand_z) / 2).margin(1));
  CHECK((*s)[Joint::kRightElbow].confidence == 0.5f);
  CHECK((*s)[Joint::kLeftHand].confidence < 1.0f);  // the other arm stays a guess

  SkeletonOptions off;
  off.tuning.forward_hand_mm = 0;
  s = MorphologicalSkeleton(d.frame, d.mask, off);
  REQUIRE(s.ok());
  CHECK((*s)[Joint::kRightHand].confidence < 1.0f);

  Drawn shallow = ArmsUnseen();
  FistAt(right_of_centre, 150, &shallow);  // less than forward_hand_mm in front
  s = MorphologicalSkeleton(shallow.frame, shallow.mask);
  REQUIRE(s.ok());
  CHECK((*s)[Joint::kRightHand].confidence < 1.0f);
}

TEST_CASE("one hand in front is the dominant hand's, two are each their side's", "[skeleton]") {
  const Point2 right_of_centre{172, 88}, left_of_centre{148, 88};
  Drawn one = ArmsUnseen();
  FistAt(left_of_centre, 450, &one);  // a right hand crossing the body, or the left hand
  Result<Skeleton> s = MorphologicalSkeleton(one.frame, one.mask);
  REQUIRE(s.ok());
  CHECK(Away(*s, Joint::kRightHand, left_of_centre) <= 1.5f);
  CHECK((*s)[Joint::kLeftHand].confidence < 1.0f);
  SkeletonOptions left_handed;
  left_handed.right_handed = false;
  s = MorphologicalSkeleton(one.frame, one.mask, left_handed);
  REQUIRE(s.ok());
  CHECK(Away(*s, Joint::kLeftHand, left_of_centre) <= 1.5f);
  CHECK((*s)[Joint::kRightHand].confidence < 1.0f);

  Drawn two = ArmsUnseen();
  FistAt(left_of_centre, 450, &two);
  FistAt(right_of_centre, 400, &two);
  s = MorphologicalSkeleton(two.frame, two.mask);
  REQUIRE(s.ok());
  CHECK(Away(*s, Joint::kLeftHand, left_of_centre) <= 1.5f);
  CHECK(Away(*s, Joint::kRightHand, right_of_centre) <= 1.5f);
  CHECK((*s)[Joint::kLeftHand].confidence == 1.0f);
  CHECK((*s)[Joint::kRightHand].confidence == 1.0f);
}

TEST_CASE("an arm seen beside the body keeps its traced hand", "[skeleton]") {
  Drawn d = Draw(ArmsOutFigure());
  FistAt({172, 88}, 450, &d);  // something in front of the right chest
  const Result<Skeleton> s = MorphologicalSkeleton(d.frame, d.mask);
  REQUIRE(s.ok());
  CHECK(PixelError(*s, ArmsOutFigure(), Joint::kRightHand) <= kLimbTolerance);
  CHECK(PixelError(*s, ArmsOutFigure(), Joint::kLeftHand) <= kLimbTolerance);
}
