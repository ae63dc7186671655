// SegmentPeople on rendered scenes of several people, against the renderer's exact
// per-person visible masks, and its single-person parity with SegmentPerson.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "lib/performer/body.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"
#include "lib/segment/people.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"

namespace depthcap {
namespace {

Scene MakeTestScene(int people, const std::string& layout, uint32_t seed) {
  Result<MotionClip> first = ProceduralMotion(MotionNames()[seed % MotionNames().size()]);
  REQUIRE(first.ok());
  SceneOptions options;
  options.people = people;
  options.layout = layout;
  options.seed = seed;
  Result<Scene> scene = MakeScene(options, std::move(*first));
  REQUIRE(scene.ok());
  return std::move(*scene);
}

std::vector<Mask> Masks(const PeopleSegmentation& s) {
  std::vector<Mask> m;
  for (const SegmentedPerson& p : s.people) m.push_back(p.mask);
  return m;
}

// Over 3 seeds x 4 frames of a side-by-side scene: people found (matched at IoU >= 0.3)
// with IoU > 0.85 per true person, and false people per frame.
struct SideBySide {
  double good = 0;  // share of true people found with IoU > 0.85
  double false_per_frame = 0;
  bool ordered = true;  // median depths ascending in every frame
};

SideBySide MeasureSideBySide(int people) {
  SideBySide r;
  int good = 0, truth = 0, false_people = 0, frames = 0;
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const Scene scene = MakeTestScene(people, "side-by-side", seed);
    const PerformerRenderer renderer(SceneRoom(scene, seed), 320, 240);
    for (int i = 0; i < 4; ++i, ++frames) {
      const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(scene, scene.loop_s * (i + 0.5) / 4),
                                                          FrameSeed(seed, static_cast<uint64_t>(i)));
      const Result<PeopleSegmentation> s = SegmentPeople(f.frame);
      REQUIRE(s.ok());
      const PeopleMatch m = MatchPeople(Masks(*s), f.visible, 0.3);
      for (double iou : m.iou_of_truth) good += iou > 0.85;
      truth += people;
      for (int t : m.truth_of_found) false_people += t < 0;
      for (size_t k = 1; k < s->people.size(); ++k)
        r.ordered = r.ordered && s->people[k - 1].stats.median_depth_mm <= s->people[k].stats.median_depth_mm;
    }
  }
  r.good = static_cast<double>(good) / truth;
  r.false_per_frame = static_cast<double>(false_people) / frames;
  return r;
}

TEST_CASE("side by side, people are found with their own masks, nearest first", "[segment][people]") {
  // Measured here: 2 people all found with IoU > 0.85 and no false people; 3: all,
  // 0.08 false people per frame; 4: 81% found, 0.08 false per frame (people at the
  // image's side, or split by a box, are missed; docs/multi-person.md).
  const SideBySide two = MeasureSideBySide(2), three = MeasureSideBySide(3), four = MeasureSideBySide(4);
  INFO("good share 2/3/4: " << two.good << " " << three.good << " " << four.good << "; false per frame "
                            << two.false_per_frame << " " << three.false_per_frame << " " << four.false_per_frame);
  // The rendered depth differs a little between x86-64 and arm64 (not yet traced),
  // and so do these figures: 2 people 1.0 found / 0 false here, 0.92 / 0 on arm64.
  CHECK(two.good >= 0.9);
  CHECK(two.false_per_frame <= 0.1);
  CHECK(three.good >= 0.85);
  CHECK(three.false_per_frame <= 0.2);
  CHECK(four.good >= 0.7);
  CHECK(four.false_per_frame <= 0.25);
  CHECK((two.ordered && three.ordered && four.ordered));
}

TEST_CASE("passing: the walker always, the one behind while half of them shows", "[segment][people]") {
  const uint32_t seed = 3;
  const Scene scene = MakeTestScene(2, "passing", seed);
  const PerformerRenderer renderer(SceneRoom(scene, seed), 320, 240);
  int hidden_frames = 0;
  for (int i = 0; i < 12; ++i) {
    const std::vector<PerformerInstance> people = SceneAt(scene, scene.loop_s * (i + 0.5) / 24);  // one way
    const MultiPerformerFrame f = renderer.RenderPeople(people, FrameSeed(seed, static_cast<uint64_t>(i)));
    const Result<PeopleSegmentation> s = SegmentPeople(f.frame);
    REQUIRE(s.ok());
    const PeopleMatch m = MatchPeople(Masks(*s), f.visible, 0.3);
    INFO("frame " << i << ": " << s->people.size() << " found");
    CHECK(m.iou_of_truth[1] > 0.8);  // the walker, in front
    const size_t alone = renderer.RenderPeople({people[0]}, 0, false).visible[0].count();
    if (2 * f.visible[0].count() >= alone) {
      CHECK(m.iou_of_truth[0] > 0.6);
    } else {
      ++hidden_frames;
    }
    for (int t : m.truth_of_found) CHECK(t >= 0);  // no false people
  }
  CHECK(hidden_frames > 0);  // the walk does pass in front
}

TEST_CASE("nobody is found in empty and furnished rooms", "[segment][people]") {
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    const PerformerRenderer renderer(RandomRoom(seed, 0, 2500), 320, 240);
    const MultiPerformerFrame f = renderer.RenderPeople({}, seed);
    const Result<PeopleSegmentation> s = SegmentPeople(f.frame);
    REQUIRE(s.ok());
    INFO("room seed " << seed);
    CHECK(s->people.empty());
  }
}

TEST_CASE("someone too low for a new person is a doubtful region, not a person", "[segment][people]") {
  // Two side by side, the second 0.9 m tall (as someone crouching), over 12 rooms:
  // the low one is mostly refused as a person by the height check and given back as
  // doubtful with their own mask (they are a person where they are SegmentPerson's
  // choice, which needs no height, and sometimes they merge with the room behind).
  // Doubtful regions never overlap a person's mask; with both standing, no doubtful
  // region is a person.
  int as_doubtful = 0, as_person = 0;
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    INFO("seed " << seed);
    Scene scene = MakeTestScene(2, "side-by-side", seed);
    const PerformerRenderer renderer(SceneRoom(scene, seed), 320, 240);
    const MultiPerformerFrame tall = renderer.RenderPeople(SceneAt(scene, 0), FrameSeed(seed, 0));
    const Result<PeopleSegmentation> both = SegmentPeople(tall.frame);
    REQUIRE(both.ok());
    for (const SegmentedPerson& d : both->doubtful)
      for (const Mask& truth : tall.visible) CHECK(MatchPeople({d.mask}, {truth}, 0.5).truth_of_found[0] < 0);
    scene.people[1].motion.body.height_mm = 900;
    const MultiPerformerFrame low = renderer.RenderPeople(SceneAt(scene, 0), FrameSeed(seed, 0));
    const Result<PeopleSegmentation> s = SegmentPeople(low.frame);
    REQUIRE(s.ok());
    size_t overlap = 0;
    for (const SegmentedPerson& d : s->doubtful)
      for (const SegmentedPerson& p : s->people)
        for (size_t k = 0; k < d.mask.data.size(); ++k) overlap += d.mask.data[k] && p.mask.data[k];
    CHECK(overlap == 0);
    std::vector<Mask> doubtful;
    for (const SegmentedPerson& d : s->doubtful) doubtful.push_back(d.mask);
    as_doubtful += MatchPeople(doubtful, low.visible, 0.3).iou_of_truth[1] > 0.85;
    as_person += MatchPeople(Masks(*s), low.visible, 0.3).iou_of_truth[1] > 0.85;
  }
  WARN("low person as doubtful in " << as_doubtful << ", as a person in " << as_person << " of 12 rooms");
  CHECK(as_doubtful >= 2);  // 4 on x86-64, 3 on arm64 (the renderer's depths differ a little)
  CHECK(as_person <= 4);
}

TEST_CASE("max_people keeps the nearest and counts the rest", "[segment][people]") {
  const uint32_t seed = 1;
  const Scene scene = MakeTestScene(4, "side-by-side", seed);
  const PerformerRenderer renderer(SceneRoom(scene, seed), 320, 240);
  const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(scene, 0), FrameSeed(seed, 0));
  const Result<PeopleSegmentation> all = SegmentPeople(f.frame);
  REQUIRE(all.ok());
  REQUIRE(all->people.size() == 4);
  CHECK(all->dropped == 0);
  for (int max = 1; max <= 3; ++max) {
    const Result<PeopleSegmentation> some = SegmentPeople(f.frame, {}, max);
    REQUIRE(some.ok());
    REQUIRE(some->people.size() == static_cast<size_t>(max));
    CHECK(some->dropped == static_cast<size_t>(4 - max));
    for (int k = 0; k < max; ++k) CHECK(some->people[k].mask.data == all->people[k].mask.data);
  }
  CHECK(SegmentPeople(f.frame, {}, 0).status().code() == StatusCode::kInvalidArgument);
  CHECK(SegmentPeople(f.frame, {}, kMaxSegmentPeople + 1).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("two people shoulder to shoulder at one depth are cut apart", "[segment][people]") {
  const RoomSpec room = RandomRoom(5, 0, 2500);
  const PerformerRenderer renderer(room, 320, 240);
  BodyShape shape;
  const Pose rest = PoseFromAngles(shape, RestAngles());
  const std::vector<PerformerInstance> people = {{shape, rest, {-260, 2500, 0}}, {shape, rest, {260, 2500, 0}}};
  const MultiPerformerFrame f = renderer.RenderPeople(people, 11);
  const Result<PeopleSegmentation> s = SegmentPeople(f.frame);
  REQUIRE(s.ok());
  REQUIRE(s->people.size() == 2);
  const PeopleMatch m = MatchPeople(Masks(*s), f.visible, 0.3);
  CHECK(m.iou_of_truth[0] > 0.8);
  CHECK(m.iou_of_truth[1] > 0.8);
  CHECK((s->people[0].cut && s->people[1].cut));
}

TEST_CASE("people eq. (1)'s threshold cuts through are joined again", "[segment][people]") {
  // Scenes of 4 people in every layout (3 seeds x 4 frames each): with people at
  // several depths the threshold often falls inside one of them, whose front and back
  // are then in different classes. Counted: true people with at least 500 visible
  // pixels found (IoU >= 0.3), and false people, with the join and with the classes
  // labelled apart (x86-64: 174 and 167 of 189 found; arm64, whose rendered depths
  // differ a little, 168 and 162 of 185); the nearest person is the same either way.
  PeopleTuning apart;
  apart.join_across_threshold = false;
  int visible = 0, found_joined = 0, found_apart = 0, false_joined = 0, false_apart = 0;
  for (const std::string layout : {"side-by-side", "crossing", "passing", "mixed"})
    for (uint32_t seed = 1; seed <= 3; ++seed) {
      const Scene scene = MakeTestScene(4, layout, seed);
      const PerformerRenderer renderer(SceneRoom(scene, seed), 320, 240);
      for (int i = 0; i < 4; ++i) {
        const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(scene, scene.loop_s * (i + 0.5) / 4),
                                                            FrameSeed(seed, static_cast<uint64_t>(i)));
        const Result<PeopleSegmentation> joined = SegmentPeople(f.frame);
        const Result<PeopleSegmentation> labelled_apart = SegmentPeople(f.frame, {}, kMaxSegmentPeople, apart);
        REQUIRE(joined.ok());
        REQUIRE(labelled_apart.ok());
        if (!joined->people.empty() && !labelled_apart->people.empty())
          CHECK(joined->people[0].mask.data == labelled_apart->people[0].mask.data);
        const PeopleMatch with = MatchPeople(Masks(*joined), f.visible, 0.3);
        const PeopleMatch without = MatchPeople(Masks(*labelled_apart), f.visible, 0.3);
        for (size_t t = 0; t < f.visible.size(); ++t) {
          if (f.visible[t].count() < 500) continue;
          ++visible;
          found_joined += with.found_of_truth[t] >= 0;
          found_apart += without.found_of_truth[t] >= 0;
        }
        for (int t : with.truth_of_found) false_joined += t < 0;
        for (int t : without.truth_of_found) false_apart += t < 0;
      }
    }
  WARN("found " << found_joined << " of " << visible << " with the join, " << found_apart << " apart");
  WARN("false people " << false_joined << " with the join, " << false_apart << " apart");
  CHECK(found_joined >= found_apart + 4);
  CHECK(false_joined <= false_apart + 2);
}

TEST_CASE("one person: the nearest is exactly SegmentPerson's", "[segment][people]") {
  const Placement where;
  const PerformerRenderer renderer(RandomRoom(2, where.x_mm, where.z_mm), 320, 240);
  int frames = 0, with_false_person = 0;
  for (const std::string& name : MotionNames()) {
    const Result<MotionClip> clip = ProceduralMotion(name);
    REQUIRE(clip.ok());
    for (int i = 0; i < 3; ++i) {
      const PerformerFrame f = renderer.Render(clip->body, SampleMotion(*clip, clip->duration_s * i / 3), where,
                                               21 + static_cast<uint32_t>(i));
      const Result<Segmentation> one = SegmentPerson(f.frame);
      const Result<PeopleSegmentation> all = SegmentPeople(f.frame);
      REQUIRE(one.ok());
      REQUIRE(all.ok());
      INFO(name << " frame " << i);
      ++frames;
      REQUIRE(!all->people.empty());
      if (all->people.size() > 1) {  // a false second person: the exactness is not claimed
        ++with_false_person;
        continue;
      }
      CHECK(all->people[0].mask.data == one->mask.data);
      CHECK(all->people[0].stats.pixel_count == one->stats.pixel_count);
      CHECK(all->people[0].stats.median_depth_mm == one->stats.median_depth_mm);
      CHECK(all->floor_removed == one->floor_removed);
    }
  }
  // None here; on arm64, whose rendered depth differs a little, 1 of these 27 frames.
  CHECK(with_false_person <= 2);
  CHECK(frames - with_false_person >= 25);  // compared exactly
}

TEST_CASE("bad frames are refused and an all-zero frame has nobody", "[segment][people]") {
  CHECK(SegmentPeople(DepthFrame{}).status().code() == StatusCode::kInvalidArgument);
  DepthFrame zero;
  zero.width = 32, zero.height = 24;
  zero.depth_mm.assign(32 * 24, 0);
  zero.intrinsics = Intrinsics::KinectV1(32, 24);
  const Result<PeopleSegmentation> s = SegmentPeople(zero);
  REQUIRE(s.ok());
  CHECK(s->people.empty());
}

}  // namespace
}  // namespace depthcap
