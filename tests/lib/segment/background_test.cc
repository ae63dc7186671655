// BackgroundModel (the learned empty room) on hand-made frames, against its contract,
// and on rendered scenes of several people in furnished rooms: the room's furniture
// stops being false people, and the people are still found.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"
#include "lib/segment/background.h"
#include "lib/segment/people.h"
#include "lib/synth/room.h"

namespace depthcap {
namespace {

constexpr int kW = 32, kH = 24;

DepthFrame Flat(uint16_t depth_mm) {
  DepthFrame f(kW, kH, Intrinsics::KinectV1(kW, kH));
  for (uint16_t& d : f.depth_mm) d = depth_mm;
  return f;
}

// `frame` with the rectangle [u0, u1) x [v0, v1) at `depth_mm`.
DepthFrame WithBlock(DepthFrame frame, int u0, int v0, int u1, int v1, uint16_t depth_mm) {
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) frame.at(u, v) = depth_mm;
  return frame;
}

BackgroundModel Learned(const DepthFrame& room, int frames = 3, int reveal = 4) {
  BackgroundModel m({frames, reveal});
  DepthFrame out;
  for (int i = 0; i < frames; ++i) {
    m.Apply(room, &out);
    CHECK(std::all_of(out.depth_mm.begin(), out.depth_mm.end(), [](uint16_t d) { return d == 0; }));
  }
  CHECK_FALSE(m.learning());
  return m;
}

size_t Kept(const DepthFrame& f) {
  return static_cast<size_t>(std::count_if(f.depth_mm.begin(), f.depth_mm.end(), [](uint16_t d) { return d != 0; }));
}

TEST_CASE("background margin: 30 mm plus 7.4 mm per square metre", "[segment][background]") {
  CHECK(BackgroundMarginMm(0) == 30);
  CHECK(BackgroundMarginMm(2000) == 59);
  CHECK(BackgroundMarginMm(3000) == 96);
  CHECK(BackgroundMarginMm(4000) == 148);
  CHECK(BackgroundMarginMm(65535) > BackgroundMarginMm(10000));
}

TEST_CASE("background off: every frame passes unchanged", "[segment][background]") {
  BackgroundModel m;
  CHECK_FALSE(m.enabled());
  const DepthFrame f = WithBlock(Flat(3000), 4, 4, 10, 20, 2000);
  DepthFrame out;
  for (int i = 0; i < 3; ++i) {
    m.Apply(f, &out);
    CHECK(out.depth_mm == f.depth_mm);
  }
}

TEST_CASE("background: the room goes, what stands in front of it stays exactly", "[segment][background]") {
  const DepthFrame room = WithBlock(Flat(3000), 20, 10, 30, 24, 2400);  // a wall and a box
  BackgroundModel m = Learned(room);
  DepthFrame out;
  m.Apply(room, &out);
  CHECK(Kept(out) == 0);
  // Within the margin of the wall (96 mm at 3 m) is the wall; beyond it is kept.
  m.Apply(Flat(3000 - 96), &out);
  CHECK(Kept(out) == 0);
  DepthFrame person = WithBlock(room, 4, 2, 10, 22, 2600);
  m.Apply(person, &out);
  CHECK(Kept(out) == 6 * 20);
  for (int v = 2; v < 22; ++v)
    for (int u = 4; u < 10; ++u) CHECK(out.at(u, v) == 2600);
  CHECK(out.frame_number == person.frame_number);
  CHECK(out.intrinsics.fx == person.intrinsics.fx);
  // In front of the box by more than its margin (2400: 72 mm), and not beside its edge.
  m.Apply(WithBlock(room, 22, 12, 28, 22, 2300), &out);
  CHECK(Kept(out) == 6 * 10);
}

TEST_CASE("background: a pixel beside a depth edge of the room is judged by its nearer side", "[segment][background]") {
  const DepthFrame room = WithBlock(Flat(4000), 16, 0, 32, 24, 2000);
  BackgroundModel m = Learned(room);
  DepthFrame out;
  // The edge flickering: the wall's last column reads the box's depth and back.
  DepthFrame flicker = room;
  for (int v = 0; v < kH; ++v) flicker.at(15, v) = 2010;
  m.Apply(flicker, &out);
  CHECK(Kept(out) == 0);
  // A person at 3 m in front of the wall: the column touching the box is taken for it.
  m.Apply(WithBlock(room, 8, 0, 16, 24, 3000), &out);
  CHECK(Kept(out) == 7 * kH);
}

TEST_CASE("background: the deepest learned reading counts, and pixels with none keep everything",
          "[segment][background]") {
  BackgroundModel m({2, 4});
  DepthFrame out;
  DepthFrame first = Flat(3000), second = Flat(2800);  // the second nearer: the deeper stays
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < kW; ++u) first.at(u, v) = second.at(u, v) = 0;  // rows 0-2 never read
  first.at(5, 12) = 0;                                                  // no reading at first, then 2800
  m.Apply(first, &out);
  m.Apply(second, &out);
  // 2950 is within the margin of 3000 (96 mm), and deeper than (5, 12)'s 2800; rows 0
  // and 1 have no background around them, row 2 is judged by row 3.
  m.Apply(Flat(2950), &out);
  CHECK(Kept(out) == 2 * kW);
  for (int u = 0; u < kW; ++u) CHECK((out.at(u, 0) == 2950 && out.at(u, 1) == 2950 && out.at(u, 2) == 0));
  // They keep even a reading that stays put: nothing is learned there after the room.
  for (int i = 0; i < 20; ++i) m.Apply(Flat(2950), &out);
  CHECK(Kept(out) == 2 * kW);
}

TEST_CASE("background: a person standing still never becomes the room", "[segment][background]") {
  const DepthFrame room = Flat(3500);
  BackgroundModel m = Learned(room);
  const DepthFrame person = WithBlock(room, 10, 2, 16, 22, 2500);
  DepthFrame out;
  for (int i = 0; i < 200; ++i) {
    m.Apply(person, &out);
    REQUIRE(Kept(out) == 6 * 20);
  }
}

TEST_CASE("background: what hid the room is uncovered after reveal_frames steady frames", "[segment][background]") {
  // Someone stood at 2 m while the room was learned; they leave, and after 4 frames
  // of the wall a person at 3 m where they stood is seen.
  const DepthFrame wall = Flat(4000);
  BackgroundModel m = Learned(WithBlock(wall, 10, 0, 20, 24, 2000), 3, 4);
  const DepthFrame there = WithBlock(wall, 12, 4, 18, 20, 3000);
  DepthFrame out;
  m.Apply(there, &out);
  CHECK(Kept(out) == 0);  // behind what was learned: taken for the room
  SECTION("steady readings uncover") {
    for (int i = 0; i < 4; ++i) m.Apply(wall, &out);
    m.Apply(there, &out);
    CHECK(Kept(out) == 6 * 16);
  }
  SECTION("an unsteady one does not") {
    for (int i = 0; i < 8; ++i) m.Apply(i % 2 ? wall : Flat(3000), &out);
    m.Apply(there, &out);
    CHECK(Kept(out) == 0);
  }
  SECTION("an interrupted run starts again") {
    for (int i = 0; i < 3; ++i) m.Apply(wall, &out);
    m.Apply(WithBlock(wall, 10, 0, 20, 24, 2000), &out);
    for (int i = 0; i < 3; ++i) m.Apply(wall, &out);
    m.Apply(there, &out);
    CHECK(Kept(out) == 0);
  }
}

TEST_CASE("background: another frame size learns again; Reset forgets; malformed frames pass",
          "[segment][background]") {
  BackgroundModel m = Learned(Flat(3000));
  DepthFrame big(kW * 2, kH, Intrinsics::KinectV1(kW * 2, kH)), out;
  m.Apply(big, &out);
  CHECK(m.learning());
  CHECK(out.width == kW * 2);
  DepthFrame bad = Flat(3000);
  bad.depth_mm.pop_back();
  m.Apply(bad, &out);
  CHECK(out.depth_mm == bad.depth_mm);
  m.Reset();
  m.Apply(Flat(3000), &out);
  CHECK(Kept(out) == 0);
  CHECK(m.learning());
}

// Side-by-side scenes of 2 to 4 performers in furnished rooms (3 seeds x 4 frames each),
// SegmentPeople with and without the room learned from 10 frames of it empty.
struct Tally {
  int found = 0, truth = 0, frames = 0;
  int false_people = 0;  // found with IoU < 0.5 against every person
  int furniture = 0;     // of those, with less than half of their pixels on anybody
};

bool MostlyNobody(const Mask& found, const std::vector<Mask>& people) {
  size_t on = 0;
  for (size_t i = 0; i < found.data.size(); ++i) {
    bool anybody = false;
    for (const Mask& p : people) anybody = anybody || p.data[i];
    on += found.data[i] && anybody;
  }
  return 2 * on < found.count();
}

Tally MeasureScenes(bool learn_room) {
  Tally t;
  for (int people = 2; people <= 4; ++people) {
    for (uint32_t seed = 1; seed <= 3; ++seed) {
      Result<MotionClip> motion = ProceduralMotion(MotionNames()[seed % MotionNames().size()]);
      REQUIRE(motion.ok());
      SceneOptions options;
      options.people = people, options.layout = "side-by-side", options.seed = seed;
      Result<Scene> scene = MakeScene(options, std::move(*motion));
      REQUIRE(scene.ok());
      const PerformerRenderer renderer(SceneRoom(*scene, seed), 320, 240);
      BackgroundModel room({learn_room ? 10 : 0, 15});
      DepthFrame frame;
      for (int i = 0; i < 10 && learn_room; ++i)
        room.Apply(renderer.RenderPeople({}, FrameSeed(seed, 100 + i)).frame, &frame);
      for (int i = 0; i < 4; ++i, ++t.frames) {
        const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(*scene, scene->loop_s * (i + 0.5) / 4),
                                                            FrameSeed(seed, static_cast<uint64_t>(i)));
        room.Apply(f.frame, &frame);
        const Result<PeopleSegmentation> s = SegmentPeople(frame);
        REQUIRE(s.ok());
        std::vector<Mask> masks;
        for (const SegmentedPerson& p : s->people) masks.push_back(p.mask);
        const PeopleMatch m = MatchPeople(masks, f.visible, 0.5);
        for (double iou : m.iou_of_truth) t.found += iou >= 0.5;
        t.truth += people;
        for (size_t k = 0; k < masks.size(); ++k) {
          if (m.truth_of_found[k] >= 0) continue;
          ++t.false_people;
          t.furniture += MostlyNobody(masks[k], f.visible);
        }
      }
    }
  }
  return t;
}

TEST_CASE("background: in furnished rooms the furniture goes, the people stay", "[segment][background]") {
  const Tally without = MeasureScenes(false), with = MeasureScenes(true);
  INFO("found " << without.found << " -> " << with.found << " of " << with.truth << "; false people "
                << without.false_people << " -> " << with.false_people << ", furniture " << without.furniture << " -> "
                << with.furniture << " in " << with.frames << " frames");
  CHECK(without.furniture > 0);  // the scenes do hold furniture segmentation takes for people
  CHECK(with.furniture == 0);
  CHECK(with.false_people <= without.false_people);
  CHECK(with.found >= without.found);
}

}  // namespace
}  // namespace depthcap
