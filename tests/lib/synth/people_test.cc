// CompositePeople: people moved along the floor, their truths moved with their
// pixels, z-order between them, determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "lib/synth/people.h"

namespace depthcap {
namespace {

constexpr int kW = 320, kH = 240;

// A flat upright slab (constant depth) over pixels [u0, u1] x [v0, v1] at z_mm, and a
// skeleton whose joints lie on it, spread over it away from its edges.
struct Slab {
  DepthFrame frame;
  Skeleton truth;
};
Slab MakeSlab(int u0, int u1, int v0, int v1, uint16_t z_mm) {
  Slab s{DepthFrame(kW, kH, Intrinsics::KinectV1(kW, kH)), {}};
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) s.frame.at(u, v) = z_mm;
  for (size_t j = 0; j < kJointCount; ++j) {
    const int u = u0 + 4 + static_cast<int>(j % 3) * (u1 - u0 - 8) / 2;  // 4 pixels in from the edges
    const int v = v0 + 4 + static_cast<int>(j / 3) * (v1 - v0 - 8) / 4;
    JointState& js = s.truth.joints[j];
    js.position = Unproject(s.frame.intrinsics, static_cast<float>(u), static_cast<float>(v), z_mm);
    js.pixel = {static_cast<float>(u), static_cast<float>(v)};
    js.confidence = 1;
  }
  return s;
}

// A room with only a far wall and an exact sensor (no noise, holes or quantisation).
RoomSpec QuietRoom(double pitch_deg) {
  RoomSpec room;
  room.camera_height_mm = 700;  // the floor is in view from 1.7 m
  room.camera_pitch_deg = pitch_deg;
  room.back_wall_mm = 5500;
  room.sensor.noise_per_m2_mm = 0;
  room.sensor.disparity_constant = 0;
  room.sensor.projector_shadows = false;
  room.sensor.edge_dropout_rate = 0;
  room.sensor.dropout_rate = 0;
  return room;
}

TEST_CASE("a moved person's truth lands on their own pixels at their depth") {
  for (double pitch : {0.0, 6.0}) {
    const RoomSpec room = QuietRoom(pitch);
    const Slab a = MakeSlab(140, 180, 60, 200, 2500);
    const FloorSpot spot = PersonFloorSpot(a.frame, room);
    for (double z : {1900.0, 3400.0}) {  // nearer (magnified) and farther
      PersonPlacement p{&a.frame, &a.truth, FloorMove(spot, -400, z)};
      const PeopleComposite c = CompositePeople({&p, 1}, room, 7);
      REQUIRE(c.truth.size() == 1);
      REQUIRE(c.skeletons.size() == 1);
      for (const JointState& j : c.skeletons[0].joints) {
        const int u = static_cast<int>(std::lround(j.pixel.u)), v = static_cast<int>(std::lround(j.pixel.v));
        REQUIRE(u >= 0);
        REQUIRE(u < kW);
        REQUIRE(v >= 0);
        REQUIRE(v < kH);
        CHECK(c.truth[0].at(u, v) == 1);
        CHECK(std::abs(c.frame.at(u, v) - j.position.z) <= 2.0f);  // the slab is flat: its depth is the joint's
      }
      // The person stands on the floor where asked (within a pixel's size).
      DepthFrame only(kW, kH, a.frame.intrinsics);
      for (size_t i = 0; i < only.depth_mm.size(); ++i)
        if (c.truth[0].data[i]) only.depth_mm[i] = c.frame.depth_mm[i];
      const FloorSpot at = PersonFloorSpot(only, room);
      CHECK(std::abs(at.lowest_mm) < 25);
      CHECK(std::abs(at.x_mm - -400) < 25);
      CHECK(std::abs(at.z_mm - z) < 25);
      // Moved nearer, the person covers more pixels; farther, fewer.
      const size_t before = static_cast<size_t>(41 * 141);
      if (z < 2500) CHECK(c.truth[0].count() > before);
      if (z > 2500) CHECK(c.truth[0].count() < before);
    }
  }
}

TEST_CASE("the nearer person hides the farther where they overlap, whatever the order") {
  const RoomSpec room = QuietRoom(3);
  const Slab a = MakeSlab(120, 170, 60, 200, 2500), b = MakeSlab(150, 200, 60, 200, 2500);
  const FloorSpot sa = PersonFloorSpot(a.frame, room), sb = PersonFloorSpot(b.frame, room);
  PersonPlacement near{&a.frame, &a.truth, FloorMove(sa, -100, 2200)};
  PersonPlacement far{&b.frame, &b.truth, FloorMove(sb, 100, 3000)};
  for (bool near_first : {true, false}) {
    const std::vector<PersonPlacement> order = near_first ? std::vector{near, far} : std::vector{far, near};
    const PeopleComposite c = CompositePeople(order, room, 3);
    const Mask& n = c.truth[near_first ? 0 : 1];
    const Mask& f = c.truth[near_first ? 1 : 0];
    size_t overlap = 0, far_seen = 0;
    for (size_t i = 0; i < n.data.size(); ++i) {
      REQUIRE(!(n.data[i] && f.data[i]));  // a pixel belongs to one person
      far_seen += f.data[i];
      if (n.data[i]) CHECK(std::abs(c.frame.depth_mm[i] - 2200) < 30);
      if (f.data[i]) CHECK(std::abs(c.frame.depth_mm[i] - 3000) < 30);
    }
    // The farther one alone covers pixels the nearer one takes here.
    const PeopleComposite alone = CompositePeople({&far, 1}, room, 3);
    for (size_t i = 0; i < n.data.size(); ++i) overlap += alone.truth[0].data[i] && n.data[i];
    CHECK(overlap > 100);
    CHECK(far_seen + overlap == alone.truth[0].count());
  }
}

TEST_CASE("composites are deterministic and the seed drives the sensor model") {
  RoomSpec room = RoomForPeople(5, std::vector<FloorPosition>{{-500, 2400}, {600, 3300}});
  room.camera_height_mm = 900;
  const Slab a = MakeSlab(120, 170, 60, 200, 2500), b = MakeSlab(150, 200, 60, 200, 2600);
  const std::vector<PersonPlacement> people{{&a.frame, &a.truth, FloorMove(PersonFloorSpot(a.frame, room), -500, 2400)},
                                            {&b.frame, &b.truth, FloorMove(PersonFloorSpot(b.frame, room), 600, 3300)}};
  const PeopleComposite c1 = CompositePeople(people, room, 11), c2 = CompositePeople(people, room, 11);
  CHECK(c1.frame.depth_mm == c2.frame.depth_mm);
  CHECK(c1.truth[0].data == c2.truth[0].data);
  CHECK(c1.truth[1].data == c2.truth[1].data);
  const PeopleComposite c3 = CompositePeople(people, room, 12);
  CHECK(c3.frame.depth_mm != c1.frame.depth_mm);
  CHECK(c3.truth[0].data == c1.truth[0].data);  // the truth is before the sensor model
}

TEST_CASE("RoomForPeople keeps boxes off every person and the wall behind them") {
  const std::vector<FloorPosition> at{{-500, 2400}, {600, 3300}};
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const RoomSpec room = RoomForPeople(seed, at);
    CHECK(room.back_wall_mm >= 4300);
    for (const RoomBox& b : room.boxes)
      for (const FloorPosition& p : at)
        CHECK((std::abs(p.x_mm - b.center_x_mm) > b.width_mm / 2 + 450 ||
               std::abs(p.z_mm - b.center_z_mm) > b.depth_mm / 2 + 450));
  }
}

}  // namespace
}  // namespace depthcap
