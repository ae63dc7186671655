// SegmentPerson on generated frames (a box person alone, and in furnished rooms) and on
// degenerate frames.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lib/segment/floor.h"
#include "lib/segment/segment.h"
#include "lib/segment/segment_steps.h"
#include "lib/synth/room.h"
#include "tests/support/box_person.h"
#include "tests/support/set_pixels_box.h"

namespace depthcap {
namespace {

using testing::BoxPersonInRoom;
using testing::NonZero;

RoomSpec PlainRoom() {
  RoomSpec room;
  room.camera_height_mm = 1000;
  room.camera_pitch_deg = 4;
  room.back_wall_mm = 4200;
  return room;
}

TEST_CASE("SegmentPerson keeps the whole person when the background is already gone", "[segment]") {
  for (bool arm_forward : {false, true}) {
    const DepthFrame person = BoxPersonInRoom(PlainRoom(), 320, 240, 150, 2600, arm_forward);
    const Result<Segmentation> seg = SegmentPerson(person);
    REQUIRE(seg.ok());
    CHECK_FALSE(seg->background_split);
    CHECK_FALSE(seg->floor_removed);
    CHECK(MaskIoU(seg->mask, NonZero(person)) > 0.99);
  }
}

TEST_CASE("SegmentPerson finds a box person in furnished rooms", "[segment]") {
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    const DepthFrame person = BoxPersonInRoom(PlainRoom(), 320, 240, 0, 2600, seed % 2 == 0);
    const Composite scene = CompositePerson(person, seed);
    const Result<Segmentation> seg = SegmentPerson(scene.frame);
    INFO("seed " << seed);
    REQUIRE(seg.ok());
    CHECK(seg->floor_removed);
    CHECK(MaskIoU(seg->mask, scene.truth) > 0.9);
    CHECK(seg->stats.median_depth_mm == Approx(2600).margin(250));
  }
}

TEST_CASE("Prepare's box is its candidates' bounding box", "[segment]") {
  // Alone (the background already gone), in furnished rooms (the floor removed), and
  // with a far plane that drops the room's back.
  std::vector<DepthFrame> frames{BoxPersonInRoom(PlainRoom(), 320, 240, 150, 2600, false)};
  for (uint32_t seed = 1; seed <= 4; ++seed)
    frames.push_back(CompositePerson(BoxPersonInRoom(PlainRoom(), 320, 240, 0, 2600, seed % 2 == 0), seed).frame);
  for (size_t i = 0; i < frames.size(); ++i) {
    for (uint16_t far : {uint16_t{0}, uint16_t{3000}}) {
      SegmenterOptions o;
      o.far_plane_mm = far;
      const segment_steps::Prepared prep = segment_steps::Prepare(frames[i], o);
      const Region expected = testing::SetPixelsBox(prep.candidates);
      INFO("frame " << i << ", far plane " << far);
      REQUIRE(prep.candidates.count() > 0);
      CHECK((prep.box.min_u == expected.min_u && prep.box.max_u == expected.max_u && prep.box.min_v == expected.min_v &&
             prep.box.max_v == expected.max_v));
    }
  }
  const segment_steps::Prepared blank = segment_steps::Prepare(DepthFrame(32, 24, Intrinsics::KinectV1(32, 24)), {});
  CHECK((blank.box.min_u > blank.box.max_u && blank.box.min_v > blank.box.max_v));
}

TEST_CASE("FindFloorPlane needs a floor a metre wide", "[segment]") {
  const DepthFrame person = BoxPersonInRoom(PlainRoom(), 320, 240, 0, 2600, false);
  const Composite scene = CompositePerson(person, 3);
  const FloorPlane floor = FindFloorPlane(scene.frame);
  REQUIRE(floor.valid);
  CHECK(floor.normal.y > 0.85f);  // near level, under the camera
  // The same frame with only a strip of it kept, narrower or wider than 1 m at the
  // floor's depths: too narrow to be a floor, however flat.
  for (const float half_width_mm : {350.0f, 1500.0f}) {
    DepthFrame strip = scene.frame;
    for (int v = 0; v < strip.height; ++v)
      for (int u = 0; u < strip.width; ++u) {
        const uint16_t z = strip.at(u, v);
        if (z &&
            std::fabs(Unproject(strip.intrinsics, static_cast<float>(u), static_cast<float>(v), z).x) > half_width_mm)
          strip.at(u, v) = 0;
      }
    INFO("strip " << 2 * half_width_mm << " mm wide");
    CHECK(FindFloorPlane(strip).valid == (half_width_mm > 500));
  }
}

TEST_CASE("SegmentPerson reports the person's statistics", "[segment]") {
  const DepthFrame person = BoxPersonInRoom(PlainRoom(), 320, 240, 0, 2600, false);
  const Result<Segmentation> seg = SegmentPerson(person);
  REQUIRE(seg.ok());
  const PersonStats& s = seg->stats;
  CHECK(s.pixel_count == seg->mask.count());
  CHECK(static_cast<float>(s.min_u) <= s.centroid_px.u);
  CHECK(s.centroid_px.u <= static_cast<float>(s.max_u));
  CHECK(static_cast<float>(s.min_v) <= s.centroid_px.v);
  CHECK(s.centroid_px.v <= static_cast<float>(s.max_v));
  CHECK(s.centroid_mm.x == Approx(0).margin(60));
  CHECK(s.centroid_mm.z == Approx(2600).margin(150));
  // About 1.75 m tall at 2.6 m: 1740 * 285 / 2600 = 190 pixels.
  CHECK(s.max_v - s.min_v + 1 == Approx(190).margin(15));
}

TEST_CASE("SegmentPerson removes a floor given as known", "[segment]") {
  const DepthFrame person = BoxPersonInRoom(PlainRoom(), 320, 240, 0, 2600, false);
  RoomSpec room = PlainRoom();
  const Composite scene = CompositePerson(person, 3, &room);
  SegmenterOptions options;
  const Result<Segmentation> found = SegmentPerson(scene.frame);
  REQUIRE(found.ok());
  REQUIRE(found->floor.valid);
  options.known_floor = found->floor;
  const Result<Segmentation> known = SegmentPerson(scene.frame, options);
  REQUIRE(known.ok());
  CHECK(known->floor_removed);
  CHECK(MaskIoU(known->mask, found->mask) > 0.99);
  CHECK(MaskIoU(known->mask, scene.truth) > 0.9);
}

TEST_CASE("SegmentPerson never crashes on degenerate frames", "[segment]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  SECTION("all zero") {
    const Result<Segmentation> r = SegmentPerson(DepthFrame(320, 240, k));
    CHECK(r.status().code() == StatusCode::kNotFound);
  }
  SECTION("one pixel") {
    DepthFrame f(320, 240, k);
    f.at(100, 100) = 2000;
    CHECK(SegmentPerson(f).status().code() == StatusCode::kNotFound);
  }
  SECTION("constant depth") {
    DepthFrame f(320, 240, k);
    for (uint16_t& z : f.depth_mm) z = 3000;
    const Result<Segmentation> r = SegmentPerson(f);  // a wall: whatever it is, no crash
    if (r.ok()) CHECK(r->mask.count() == r->stats.pixel_count);
    CHECK((r.ok() || r.status().code() == StatusCode::kNotFound));
  }
  SECTION("1x1 and 2x1 frames") {
    DepthFrame one(1, 1, Intrinsics::KinectV1(1, 1));
    one.depth_mm[0] = 1500;
    CHECK(SegmentPerson(one).status().code() == StatusCode::kNotFound);
    DepthFrame two(2, 1, Intrinsics::KinectV1(2, 1));
    two.depth_mm = {65535, 1};
    CHECK(SegmentPerson(two).status().code() == StatusCode::kNotFound);
  }
  SECTION("empty and inconsistent frames") {
    CHECK(SegmentPerson(DepthFrame()).status().code() == StatusCode::kInvalidArgument);
    DepthFrame bad(10, 10, k);
    bad.depth_mm.resize(5);
    CHECK(SegmentPerson(bad).status().code() == StatusCode::kInvalidArgument);
  }
  SECTION("extreme depths everywhere") {
    DepthFrame f(64, 48, Intrinsics::KinectV1(64, 48));
    for (size_t i = 0; i < f.depth_mm.size(); ++i) f.depth_mm[i] = i % 2 ? 65535 : 1;
    const Result<Segmentation> r = SegmentPerson(f);
    CHECK((r.ok() || r.status().code() == StatusCode::kNotFound));
  }
}

TEST_CASE("BareThresholdMask cuts a background-free person", "[segment]") {
  const DepthFrame person = BoxPersonInRoom(PlainRoom(), 320, 240, 0, 2600, true);
  const Mask bare = BareThresholdMask(person);
  const Mask all = NonZero(person);
  CHECK(bare.count() > 0);
  CHECK(bare.count() < all.count());  // eq. (1) alone drops part of the body
}

}  // namespace
}  // namespace depthcap
