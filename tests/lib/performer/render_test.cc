#include <catch2/catch.hpp>

#include <cmath>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"

namespace depthcap {
namespace {

RoomSpec PlainRoom() {
  RoomSpec room;
  room.camera_height_mm = 1000;
  room.camera_pitch_deg = 5;
  room.back_wall_mm = 4000;
  return room;
}

bool InMask(const PerformerFrame& f, Joint j) {
  const Point2 px = f.truth[j].pixel;
  const int u = static_cast<int>(std::lround(px.u)), v = static_cast<int>(std::lround(px.v));
  return u >= 0 && v >= 0 && u < f.mask.width && v < f.mask.height && f.mask.at(u, v) == 1;
}

TEST_CASE("the person is drawn where the ground-truth joints are, at both sizes", "[performer][render]") {
  for (const auto& [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    INFO(w << "x" << h);
    const PerformerRenderer renderer(PlainRoom(), w, h);
    const BodyShape shape;
    const PerformerFrame f = renderer.Render(shape, PoseFromAngles(shape, RestAngles()), Placement{}, 7, false);
    REQUIRE(f.frame.width == w);
    REQUIRE(f.mask.height == h);
    CHECK(f.mask.count() > static_cast<size_t>(w * h / 40));
    for (Joint j : {Joint::kHead, Joint::kNeck, Joint::kTorso}) CHECK(InMask(f, j));
    // The torso pixel's depth lies in front of the torso joint by about the trunk's depth radius.
    const JointState& torso = f.truth[Joint::kTorso];
    const uint16_t z =
        f.frame.at(static_cast<int>(std::lround(torso.pixel.u)), static_cast<int>(std::lround(torso.pixel.v)));
    const double girth = DimensionsOf(shape).trunk_radius_z;
    CHECK(z < torso.position.z);
    CHECK(z > torso.position.z - girth - 15);
    CHECK(torso.confidence == 1.0f);
  }
}

TEST_CASE("the person occludes the wall and the room shows elsewhere", "[performer][render]") {
  const PerformerRenderer renderer(PlainRoom(), 320, 240);
  const BodyShape shape;
  const Pose pose = PoseFromAngles(shape, RestAngles());
  const PerformerFrame with = renderer.Render(shape, pose, Placement{}, 1, false);
  const DepthFrame room = RenderRoomIdeal(PlainRoom(), renderer.intrinsics(), 320, 240);
  size_t nearer = 0, same = 0;
  for (size_t i = 0; i < with.mask.data.size(); ++i) {
    if (with.mask.data[i]) {
      nearer += with.frame.depth_mm[i] < room.depth_mm[i] || room.depth_mm[i] == 0;
    } else {
      same += with.frame.depth_mm[i] == room.depth_mm[i];
    }
  }
  CHECK(nearer == with.mask.count());
  CHECK(same == with.mask.data.size() - with.mask.count());
  // At the head, the wall (4 m) is hidden behind a person at 2.5 m.
  const Point2 head = with.truth[Joint::kHead].pixel;
  const int hu = static_cast<int>(std::lround(head.u)), hv = static_cast<int>(std::lround(head.v));
  CHECK(with.frame.at(hu, hv) < 2600);
  CHECK(room.at(hu, hv) > 3800);
}

TEST_CASE("nothing is drawn of a person behind the camera", "[performer][render]") {
  const PerformerRenderer renderer(PlainRoom(), 320, 240);
  const BodyShape shape;
  Placement behind;
  behind.z_mm = -1500;
  const PerformerFrame f = renderer.Render(shape, PoseFromAngles(shape, RestAngles()), behind, 1, false);
  CHECK(f.mask.count() == 0);
  CHECK(f.truth[Joint::kTorso].confidence == 0.0f);
  Placement straddling;  // half in front, half behind: only what is in front, at Z > 0
  straddling.z_mm = 100;
  const PerformerFrame g = renderer.Render(shape, PoseFromAngles(shape, RestAngles()), straddling, 1, false);
  for (size_t i = 0; i < g.mask.data.size(); ++i)
    if (g.mask.data[i]) REQUIRE(g.frame.depth_mm[i] > 0);
}

TEST_CASE("turning the person moves the right hand off the image's right", "[performer][render]") {
  const PerformerRenderer renderer(PlainRoom(), 320, 240);
  const BodyShape shape;
  const Pose pose = PoseFromAngles(shape, RestAngles());
  const PerformerFrame front = renderer.Render(shape, pose, Placement{}, 1, false);
  CHECK(front.truth[Joint::kRightHand].pixel.u > front.truth[Joint::kLeftHand].pixel.u);
  Placement back;
  back.facing_deg = 180;
  const PerformerFrame turned = renderer.Render(shape, pose, back, 1, false);
  CHECK(turned.truth[Joint::kRightHand].pixel.u < turned.truth[Joint::kLeftHand].pixel.u);
}

TEST_CASE("rendering is deterministic for a seed and the sensor model adds noise", "[performer][render]") {
  const PerformerRenderer renderer(PlainRoom(), 320, 240);
  const MotionClip m = *ProceduralMotion("punch");
  const Pose pose = SampleMotion(m, 0.3);
  const PerformerFrame a = renderer.Render(m.body, pose, Placement{}, 42);
  const PerformerFrame b = renderer.Render(m.body, pose, Placement{}, 42);
  const PerformerFrame c = renderer.Render(m.body, pose, Placement{}, 43);
  const PerformerFrame ideal = renderer.Render(m.body, pose, Placement{}, 42, false);
  CHECK(a.frame.depth_mm == b.frame.depth_mm);
  CHECK(a.frame.depth_mm != c.frame.depth_mm);
  CHECK(a.frame.depth_mm != ideal.frame.depth_mm);
  CHECK(a.mask.data == ideal.mask.data);  // the truth is the shape, before holes
  CHECK(FrameSeed(42, 0) != FrameSeed(42, 1));
}

}  // namespace
}  // namespace depthcap
