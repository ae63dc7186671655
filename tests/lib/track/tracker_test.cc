#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "lib/track/tracker.h"
#include "tests/lib/track/track_scene.h"

using namespace depthcap;
using namespace depthcap::test;

namespace {

MultiTracker Make(const TrackerOptions& options = {}) {
  Result<MultiTracker> t = MultiTracker::Create(options);
  REQUIRE(t.ok());
  return std::move(*t);
}

Path Still(Point3 p) { return Line(p, {0, 0, 0}); }

// Every event of a played scene as (frame, kind, id).
struct Seen {
  int frame;
  TrackEventKind kind;
  int id;
  bool operator==(const Seen&) const = default;
};

std::vector<Seen> Events(const Played& p) {
  std::vector<Seen> all;
  for (size_t f = 0; f < p.out.size(); ++f) {
    for (const TrackEvent& e : p.out[f].events) all.push_back({static_cast<int>(f), e.kind, e.user_id});
  }
  return all;
}

constexpr TrackEventKind kIn = TrackEventKind::kEntered;
constexpr TrackEventKind kOut = TrackEventKind::kLeft;

}  // namespace

TEST_CASE("tracker options out of range are refused, naming the option", "[track]") {
  CHECK(ValidateTrackerOptions({}).ok());
  const TrackerOptions defaults;
  CHECK(defaults.max_users == 4);
  CHECK(defaults.enter_frames == 2);
  CHECK(defaults.leave_frames == 5);
  CHECK(defaults.vanished_leave_frames == 15);
  struct Case {
    TrackerOptions options;
    std::string names;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Case> cases = {
      {{.max_users = 0}, "max_users = 0"},
      {{.max_users = 7}, "max_users = 7: must be 1 to 6"},
      {{.enter_frames = 0}, "enter_frames = 0"},
      {{.leave_frames = -1}, "leave_frames = -1"},
      {{.gate_mm = 0}, "gate_mm"},
      {{.gate_mm = nan}, "gate_mm"},
      {{.gate_mm = -5}, "gate_mm"},
      {{.gate_growth_mm = -1}, "gate_growth_mm"},
      {{.gate_growth_mm = nan}, "gate_growth_mm"},
      {{.gate_mm = 800, .max_gate_mm = 700}, "max_gate_mm = 700.000000: must be a finite distance of at least gate_mm"},
      {{.leave_frames = 10, .hidden_leave_frames = 9}, "hidden_leave_frames = 9: must be at least leave_frames (10)"},
      {{.leave_frames = 10, .vanished_leave_frames = 8},
       "vanished_leave_frames = 8: must be leave_frames (10) to hidden_leave_frames (30)"},
      {{.hidden_leave_frames = 12}, "vanished_leave_frames = 15: must be leave_frames (5) to hidden_leave_frames (12)"},
      {{.min_new_user_distance_mm = -1}, "min_new_user_distance_mm"},
      {{.min_new_user_distance_mm = nan}, "min_new_user_distance_mm"},
      {{.doubtful_hold_frames = -1}, "doubtful_hold_frames = -1: must be at least 0"},
  };
  for (const Case& c : cases) {
    const Result<MultiTracker> t = MultiTracker::Create(c.options);
    REQUIRE_FALSE(t.ok());
    CHECK(t.status().code() == StatusCode::kInvalidArgument);
    CHECK_THAT(t.status().message(), Catch::Contains(c.names));
  }
  CHECK(MultiTracker::Create({.max_users = 6}).ok());
  CHECK(MultiTracker::Create({.max_users = 1, .enter_frames = 1, .leave_frames = 1}).ok());
}

TEST_CASE("a bad detection is refused and the tracker is unchanged", "[track]") {
  MultiTracker t = Make();
  const Detection good = DetectionAt({0, 0, 2500});
  REQUIRE(t.Update(std::vector<Detection>{good}).ok());
  Detection nan = good;
  nan.centroid_mm.x = std::numeric_limits<float>::quiet_NaN();
  const Result<TrackerFrame> bad = t.Update(std::vector<Detection>{good, nan});
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.status().message(), Catch::Contains("detection 1"));
  Detection no_depth = good;
  no_depth.median_depth_mm = 0;
  CHECK_FALSE(t.Update(std::vector<Detection>{no_depth}).ok());
  // The refused frames did not count as misses: the second good frame announces.
  const Result<TrackerFrame> next = t.Update(std::vector<Detection>{good});
  REQUIRE(next.ok());
  REQUIRE(next->events.size() == 1);
  CHECK(next->events[0].kind == kIn);
}

TEST_CASE("enter and leave hysteresis fire on the exact frames", "[track]") {
  MultiTracker t = Make({.enter_frames = 3, .leave_frames = 4});
  // At the image's left edge: seen 0..9, unseen 10..20; then a tentative person seen
  // 21, 22, missed 23, seen 24..27.
  const Path path = [](int f) -> std::optional<Point3> {
    if (f <= 9 || (f >= 21 && f <= 22) || f >= 24) return Point3{-1300, 0, 2500};
    return std::nullopt;
  };
  const Played p = Play(t, {path}, 28);
  const std::vector<Seen> want = {{2, kIn, 1}, {13, kOut, 1}, {26, kIn, 2}};
  CHECK(Events(p) == want);
  for (int f = 0; f < 28; ++f) {
    INFO("frame " << f);
    const std::vector<TrackedUser>& users = p.out[static_cast<size_t>(f)].users;
    const bool present = (f >= 2 && f <= 12) || f >= 26;
    REQUIRE(users.size() == (present ? 1u : 0u));
    if (!present) continue;
    const int unseen = f >= 10 && f <= 12 ? f - 9 : 0;
    CHECK(users[0].frames_unseen == unseen);
    CHECK(users[0].matched.has_value() == (unseen == 0));
  }
}

TEST_CASE("someone appearing right beside a user waits to be announced until apart", "[track]") {
  const TrackerOptions options;  // 350 mm
  // A user standing still; from frame 5 a second detection 250 mm beside them (a
  // piece of them, or the box they stand at), which from frame 12 walks away 40 mm a
  // frame; a third person 600 mm beside the user from frame 5, announced as anyone.
  const Path user = Still({0, 0, 2500});
  const Path piece = [](int f) -> std::optional<Point3> {
    if (f < 5) return std::nullopt;
    return Point3{250.0f + 40.0f * static_cast<float>(std::max(0, f - 12)), 0, 2500};
  };
  const Path other = [](int f) -> std::optional<Point3> {
    if (f < 5) return std::nullopt;
    return Point3{-600, 0, 2500};
  };
  MultiTracker t = Make(options);
  const Played p = Play(t, {user, piece, other}, 20);
  // The user on frame 1, the one 600 mm away on frame 6 (their 2nd frame seen); the
  // near one once more than 350 mm from the user: 250 + 40 * (f - 12) >= 350 from f = 15.
  const std::vector<Seen> want = {{1, kIn, 1}, {6, kIn, 2}, {15, kIn, 3}};
  CHECK(Events(p) == want);
  // Without the rule it is announced on its second frame, like the other.
  MultiTracker plain = Make({.min_new_user_distance_mm = 0});
  const Played q = Play(plain, {user, piece, other}, 20);
  const std::vector<Seen> plain_want = {{1, kIn, 1}, {6, kIn, 2}, {6, kIn, 3}};
  CHECK(Events(q) == plain_want);
}

TEST_CASE("one missed frame loses no user", "[track]") {
  MultiTracker t = Make();
  const Played p = Play(t, {Hidden(Line({-600, 0, 2400}, {30, 0, 5}), 20, 20)}, 41);
  const std::vector<Seen> want = {{1, kIn, 1}};
  CHECK(Events(p) == want);
  REQUIRE(p.out[20].users.size() == 1);
  CHECK_FALSE(p.out[20].users[0].matched.has_value());
  CHECK(p.out[20].users[0].position_mm.x == Approx(0));  // predicted: -600 + 30 * 20
  CHECK(UserOf(p, 21, 0) == 1);
  CHECK(p.ids.switches() == 0);
}

TEST_CASE("a one-frame jump of the centroid does not carry the prediction away", "[track]") {
  // Frame 10's detection jumps 400 mm (a piece of the room merged with the person):
  // the velocity measured from it predicts 600 mm away on frame 11, beyond the gate;
  // the person, back where they stand, is still found where last seen.
  const Path jump = [](int f) -> std::optional<Point3> { return f == 10 ? Point3{400, 0, 2500} : Point3{0, 0, 2500}; };
  MultiTracker t = Make();
  const Played p = Play(t, {jump}, 30);
  CHECK(Events(p) == std::vector<Seen>{{1, kIn, 1}});
  for (int f = 1; f < 30; ++f) CHECK(UserOf(p, f, 0) == 1);
  CHECK(p.ids.switches() == 0);
}

TEST_CASE("a detection whose area jumps does not measure the velocity", "[track]") {
  // Frame 10: the person's detection takes in a piece of the room beside them (twice
  // the pixels, the centroid 400 mm over); frame 11: the piece (850 mm over) and the
  // person (back at 0) apart. Measured from frame 10, the velocity would predict the
  // user 200 mm from the piece and 400 mm from the person; not measured, the user
  // stays on the person.
  MultiTracker t = Make();
  const Detection person = DetectionAt({0, 0, 2500});
  Detection merged = DetectionAt({400, 0, 2500});
  merged.pixel_count = 2 * person.pixel_count;
  const Detection piece = DetectionAt({850, 0, 2500});
  for (int f = 0; f < 10; ++f) REQUIRE(t.Update(std::vector<Detection>{person}).ok());
  const Result<TrackerFrame> at_merge = t.Update(std::vector<Detection>{merged});
  REQUIRE(at_merge.ok());
  REQUIRE(at_merge->users.size() == 1);
  CHECK(at_merge->users[0].velocity_mm.x == Approx(0));
  const Result<TrackerFrame> apart = t.Update(std::vector<Detection>{piece, person});
  REQUIRE(apart.ok());
  REQUIRE(apart->users.size() == 1);
  CHECK(apart->users[0].id == 1);
  CHECK(apart->users[0].matched == size_t{1});  // the person, not the piece
}

TEST_CASE("a tentative piece never takes its user's detection", "[track]") {
  // Frames 10-14: the user is split in two, the upper piece drifting up from 200 to
  // 440 mm (the user follows it), the lower piece 300 mm down (tentative: too near the
  // user to be announced). On frame 15 the person is whole again, 300 mm from the
  // piece's track and 440 mm from the user's: the user takes them back, and nobody new
  // is announced.
  MultiTracker t = Make();
  const Detection whole = DetectionAt({0, 0, 2500});
  Detection lower = DetectionAt({0, -300, 2500});
  lower.pixel_count = whole.pixel_count / 2;
  std::vector<Seen> events;
  for (int f = 0; f < 30; ++f) {
    Detection upper = DetectionAt({0, static_cast<float>(200 + 60 * (f - 10)), 2500});
    upper.pixel_count = whole.pixel_count / 2;
    const std::vector<Detection> frame =
        f >= 10 && f < 15 ? std::vector<Detection>{upper, lower} : std::vector<Detection>{whole};
    const Result<TrackerFrame> out = t.Update(frame);
    REQUIRE(out.ok());
    for (const TrackEvent& e : out->events) events.push_back({f, e.kind, e.user_id});
    INFO("frame " << f);
    if (f >= 1) {
      REQUIRE(out->users.size() == 1);
      CHECK(out->users[0].matched == size_t{0});
    }
  }
  CHECK(events == std::vector<Seen>{{1, kIn, 1}});
}

TEST_CASE("a doubtful detection only continues a user, for doubtful_hold_frames", "[track]") {
  // A user bends from frame 10 on: segmentation finds only a doubtful region, 300 mm
  // lower; after 20 frames of it the user counts as missed and, missed mid-view, is
  // lost on the 15th miss.
  MultiTracker t = Make({.doubtful_hold_frames = 20});
  const Detection standing = DetectionAt({0, 0, 2500});
  Detection bent = DetectionAt({0, -300, 2500});
  bent.doubtful = true;
  std::vector<Seen> events;
  for (int f = 0; f < 50; ++f) {
    const std::vector<Detection> frame = {f < 10 ? standing : bent};
    const Result<TrackerFrame> out = t.Update(frame);
    REQUIRE(out.ok());
    for (const TrackEvent& e : out->events) events.push_back({f, e.kind, e.user_id});
    INFO("frame " << f);
    if (f >= 1 && f < 30) {
      REQUIRE(out->users.size() == 1);
      CHECK(out->users[0].matched == size_t{0});
      CHECK(out->track_of[0] == out->users[0].track);
    }
    if (f >= 30 && f < 44) {
      REQUIRE(out->users.size() == 1);
      CHECK_FALSE(out->users[0].matched.has_value());
      CHECK(out->track_of[0] == 0);
    }
    CHECK(out->dropped == 0);
  }
  CHECK(events == std::vector<Seen>{{1, kIn, 1}, {44, kOut, 1}});
  // Doubtful detections alone start nobody, take no capacity and are not dropped.
  MultiTracker fresh = Make({.max_users = 1});
  for (int f = 0; f < 10; ++f) {
    const Result<TrackerFrame> out = fresh.Update(std::vector<Detection>{bent, bent});
    REQUIRE(out.ok());
    CHECK(out->users.empty());
    CHECK(out->events.empty());
    CHECK(out->track_of == std::vector<uint64_t>{0, 0});
    CHECK(out->dropped == 0);
  }
  const Result<TrackerFrame> one = fresh.Update(std::vector<Detection>{bent, standing});
  REQUIRE(one.ok());
  CHECK(one->dropped == 0);
  CHECK(one->track_of[1] != 0);
}

TEST_CASE("two people side by side for 100 frames keep their ids", "[track]") {
  MultiTracker t = Make();
  const auto sway = [](float side) -> Path {
    return [side](int f) -> std::optional<Point3> {
      const float s = std::sin(0.3f * static_cast<float>(f));
      return Point3{side * 400 + 40 * s, 20 * s, 2500 + 60 * s * side};
    };
  };
  const Played p = Play(t, {sway(-1), sway(1)}, 100);
  CHECK(p.ids.switches() == 0);
  CHECK(p.ids.covered() == 2 * 99);  // all but the first frame, before the announcement
  CHECK(p.ids.missed() == 2);
  CHECK(t.users_announced() == 2);
  CHECK(UserOf(p, 99, 0) != UserOf(p, 99, 1));
}

TEST_CASE("two people crossing keep their ids", "[track]") {
  SECTION("walking past each other, both seen") {
    MultiTracker t = Make();
    const Played p = Play(t, {Line({-1500, 0, 2000}, {100, 0, 0}), Line({1500, 0, 2200}, {-100, 0, 0})}, 31);
    CHECK(p.ids.switches() == 0);
    CHECK(UserOf(p, 1, 0) == UserOf(p, 30, 0));
    CHECK(UserOf(p, 1, 1) == UserOf(p, 30, 1));
    CHECK(t.users_announced() == 2);
  }
  SECTION("the farther one hidden behind the nearer for 3 frames") {
    // 150 mm a frame each: back in view, the hidden one is 600 mm from where it was
    // last seen, beyond the gate; only the prediction finds it.
    MultiTracker t = Make();
    const Path near = Line({-2250, 0, 2000}, {150, 0, 0});
    const Path far = Hidden(Line({2250, 0, 2200}, {-150, 0, 0}), 14, 16);
    const Played p = Play(t, {near, far}, 31);
    CHECK(p.ids.switches() == 0);
    CHECK(UserOf(p, 30, 0) == UserOf(p, 1, 0));
    CHECK(UserOf(p, 30, 1) == UserOf(p, 1, 1));
    CHECK(UserOf(p, 17, 1) == UserOf(p, 13, 1));
    for (int f = 14; f <= 16; ++f) {
      const std::vector<TrackedUser>& users = p.out[static_cast<size_t>(f)].users;
      REQUIRE(users.size() == 2);
      const TrackedUser& hidden = users[0].id == UserOf(p, 13, 1) ? users[0] : users[1];
      CHECK_FALSE(hidden.matched.has_value());
      CHECK(hidden.frames_unseen == f - 13);
    }
    CHECK(t.users_announced() == 2);
    for (const Seen& e : Events(p)) CHECK(e.kind == kIn);
  }
}

TEST_CASE("each detection names its track, tentative or a user's, the same every frame", "[track]") {
  // Two people crossing; a third enters at frame 10 (a track before it is a user) and
  // a seven-person crowd with max_users 2 drops the rest (track 0).
  const std::vector<Path> people = {Line({-1500, 0, 2000}, {100, 0, 0}), Line({1500, 0, 2200}, {-100, 0, 0}),
                                    Hidden(Still({0, 0, 3500}), 0, 9)};
  MultiTracker t = Make();
  const Played p = Play(t, people, 31);
  std::map<int, uint64_t> track_of_person;
  for (size_t f = 0; f < p.out.size(); ++f) {
    const TrackerFrame& out = p.out[f];
    REQUIRE(out.track_of.size() == p.scene[f].detections.size());
    for (size_t i = 0; i < out.track_of.size(); ++i) {
      const int person = p.scene[f].truth[i];
      INFO("frame " << f << " person " << person);
      CHECK(out.track_of[i] != 0);
      const auto [it, first] = track_of_person.emplace(person, out.track_of[i]);
      CHECK(it->second == out.track_of[i]);  // from the person's first frame on, tentative or not
    }
    for (const TrackedUser& u : out.users) {
      if (u.matched) CHECK(out.track_of[*u.matched] == u.track);
    }
  }
  REQUIRE(track_of_person.size() == 3);
  CHECK(track_of_person[0] != track_of_person[1]);
  CHECK(track_of_person[2] != track_of_person[0]);
  CHECK(track_of_person[2] != track_of_person[1]);

  MultiTracker two = Make({.max_users = 2});
  std::vector<Detection> crowd;
  for (float k = 0; k < 7; ++k) crowd.push_back(DetectionAt({-1800.0f + 600.0f * k, 0, 2000.0f + 100.0f * k}));
  const Result<TrackerFrame> out = two.Update(crowd);
  REQUIRE(out.ok());
  CHECK(std::count(out->track_of.begin(), out->track_of.end(), uint64_t{0}) == 5);
  CHECK((out->track_of[0] != 0 && out->track_of[1] != 0));  // the nearest two
}

TEST_CASE("a person who leaves and comes back gets a new id", "[track]") {
  MultiTracker t = Make();
  // Last seen at the image's left edge: left the view sideways.
  const Played p = Play(t, {Hidden(Still({-1300, -100, 2600}), 20, 29)}, 40);
  const std::vector<Seen> want = {{1, kIn, 1}, {24, kOut, 1}, {31, kIn, 2}};
  CHECK(Events(p) == want);
  CHECK(UserOf(p, 39, 0) == 2);
  CHECK(p.ids.switches() == 1);  // the counter's rule: a new id under the same person
}

TEST_CASE("a person missed mid-view keeps the id for vanished_leave_frames", "[track]") {
  // Clear of the image's edges, nobody near: segmentation lost them, they did not leave.
  const Path short_miss = Hidden(Still({200, -100, 2600}), 20, 29);
  const Path long_miss = Hidden(Still({200, -100, 2600}), 20, 39);
  MultiTracker a = Make(), b = Make();
  const Played held = Play(a, {short_miss}, 40);
  CHECK(Events(held) == std::vector<Seen>{{1, kIn, 1}});
  REQUIRE(held.out[29].users.size() == 1);
  CHECK(held.out[29].users[0].frames_unseen == 10);
  CHECK(UserOf(held, 39, 0) == 1);
  CHECK(held.ids.switches() == 0);
  const Played lost = Play(b, {long_miss}, 50);
  const std::vector<Seen> want = {{1, kIn, 1}, {34, kOut, 1}, {41, kIn, 2}};  // the 15th frame unseen
  CHECK(Events(lost) == want);
}

TEST_CASE("a user missed beside someone else's detection is lost after leave_frames", "[track]") {
  // B, 400 mm beside A, is missed from frame 10 on: its place is not empty (A is
  // within gate_mm of it), so this is no vanished person but, say, a piece of A that
  // segmentation found for a while; it leaves on the 5th miss.
  const Path a = Still({-200, 0, 2500});
  const Path b = Hidden(Still({200, 0, 2500}), 10, 100);
  MultiTracker t = Make();
  const Played p = Play(t, {a, b}, 30);
  const std::vector<Seen> want = {{1, kIn, 1}, {1, kIn, 2}, {14, kOut, 2}};
  CHECK(Events(p) == want);
}

TEST_CASE("seven people with max_users 4: the four nearest are kept, the rest counted", "[track]") {
  const std::vector<float> depth = {3400, 2000, 3000, 2600, 3800, 2200, 4200};
  const std::set<int> nearest = {1, 5, 3, 2};
  std::vector<Path> people;
  for (size_t i = 0; i < depth.size(); ++i)
    people.push_back(Still({600.0f * static_cast<float>(i) - 1800, 0, depth[i]}));

  SECTION("all seen") {
    MultiTracker t = Make({.max_users = 4});
    const Played p = Play(t, people, 10);
    for (int f = 1; f < 10; ++f) {
      const SceneFrame& s = p.scene[static_cast<size_t>(f)];
      const TrackerFrame& out = p.out[static_cast<size_t>(f)];
      REQUIRE(out.users.size() == 4);
      std::set<int> kept;
      for (const TrackedUser& u : out.users) kept.insert(s.truth[*u.matched]);
      CHECK(kept == nearest);
      CHECK(out.dropped == 3);
    }
    CHECK(t.dropped_total() == 30);
    CHECK(p.ids.switches() == 0);
  }
  SECTION("a hidden user keeps its place; the fifth nearest is dropped") {
    people[1] = Hidden(people[1], 5, 6);
    MultiTracker t = Make({.max_users = 4});
    const Played p = Play(t, people, 10);
    CHECK(p.out[5].dropped == 3);  // 2 farther than the 4 nearest, 1 for want of a place
    CHECK(p.out[5].users.size() == 4);
    CHECK(UserOf(p, 7, 1) == UserOf(p, 4, 1));
    CHECK(t.users_announced() == 4);
    CHECK(t.dropped_total() == 3 * 10);
  }
}

TEST_CASE("the order of the detections does not change who is who", "[track]") {
  const std::vector<Path> people = {Line({-1500, 0, 2000}, {100, 0, 0}), Line({1500, 0, 2200}, {-100, 0, 0}),
                                    Line({0, 0, 3000}, {0, 0, -40})};
  MultiTracker a = Make(), b = Make();
  const Played pa = Play(a, people, 31), pb = Play(b, people, 31, {.reverse = true});
  for (int f = 0; f < 31; ++f) {
    for (int person = 0; person < 3; ++person) CHECK(UserOf(pa, f, person) == UserOf(pb, f, person));
  }
  CHECK(pa.ids.switches() == 0);
}

TEST_CASE("ids keep counting after Reset", "[track]") {
  MultiTracker t = Make({.enter_frames = 1});
  const std::vector<Detection> one = {DetectionAt({0, 0, 2000})};
  REQUIRE(t.Update(one)->users.at(0).id == 1);
  t.Reset();
  const Result<TrackerFrame> again = t.Update(one);
  REQUIRE(again.ok());
  REQUIRE(again->users.size() == 1);
  CHECK(again->users[0].id == 2);
}

TEST_CASE("walking pace crossings with partial occlusion and jitter keep the ids", "[track]") {
  // 50 mm a frame (1.5 m/s at 30 fps), 300 mm apart in depth, +-30 mm of jitter: the
  // one behind is cut, its centroid held at the edge of the one in front, for about
  // 10 frames and unseen for a few.
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const Path front = Jittered(Line({-1500, 0, 2200}, {50, 0, 0}), seed * 10, 30);
    const Path back = Jittered(Line({1500, 50, 2500}, {-50, 0, 0}), seed * 10 + 5, 30);
    MultiTracker t = Make();
    const Played p = Play(t, {front, back}, 61, {.occlusion = true});
    CHECK(FramesSeen(p, 1) < 61);  // the scene does hide the one behind
    CHECK(p.ids.switches() == 0);
    CHECK(t.users_announced() == 2);
    CHECK(UserOf(p, 60, 1) == UserOf(p, 1, 1));
  }
}

namespace {

// Person i of n at depth 1800 + 350 i mm; even ones walk right, odd ones left, all at
// 5 image columns a frame (32 to 62 mm a frame), those walking the same way 90
// columns apart: each crosses every one walking the other way within 70 frames,
// hidden for a few frames when behind.
std::vector<Path> Crowd(int n) {
  std::vector<Path> paths;
  const Intrinsics& k = Camera();
  for (int i = 0; i < n; ++i) {
    const bool right = i % 2 == 0;
    const double z = 1800 + 350 * i, rank = i / 2;
    const double u0 = right ? 40 - 90 * rank : 280 + 90 * rank, du = right ? 5 : -5;
    const Point3 start{static_cast<float>((u0 - k.cx) * z / k.fx), 0, static_cast<float>(z)};
    const Path walk = Line(start, {static_cast<float>(du * z / k.fx), 0, 0});
    paths.push_back(Jittered(walk, static_cast<uint32_t>(100 + i), 25));
  }
  return paths;
}

}  // namespace

TEST_CASE("up to six people crossing, hiding each other, keep their ids", "[track]") {
  for (int people = 2; people <= kMaxTrackedUsers; ++people) {
    INFO(people << " people");
    MultiTracker t = Make({.max_users = kMaxTrackedUsers});
    const Played p = Play(t, Crowd(people), 70, {.occlusion = true});
    CHECK(p.ids.switches() == 0);
    CHECK(t.users_announced() == people);
  }
}

TEST_CASE("a user hidden behind a nearer one is kept for hidden_leave_frames", "[track]") {
  // Frames 10 on: B stands unseen behind A (in A's line of sight, 1 m farther);
  // C, unseen as well, stands in the open.
  const Path a = Still({0, 0, 2000});
  const Path b = Hidden(Still({100, 0, 3000}), 10, 100);
  const Path c = Hidden(Still({1500, 0, 3000}), 10, 100);
  MultiTracker t = Make({.leave_frames = 5, .hidden_leave_frames = 30});
  const Played p = Play(t, {a, b, c}, 45);
  const std::vector<Seen> want = {{1, kIn, 1}, {1, kIn, 2}, {1, kIn, 3}, {14, kOut, 3}, {39, kOut, 2}};
  CHECK(Events(p) == want);
  REQUIRE(p.out[38].users.size() == 2);
  CHECK(p.out[38].users[1].frames_unseen == 29);
}

TEST_CASE("someone hidden long comes out far from where they were lost: the same user", "[track]") {
  // B stands behind A (in A's line of sight, 1 m farther), is hidden from frame 10 to
  // 36, and comes out 1 m to the side (they walked on behind A).
  const Path a = Still({0, 0, 2000});
  const Path b = Hidden(
      [](int f) {
        return std::optional<Point3>(Point3{f < 10 ? 100.0f : 1100.0f, 0, 3000});
      },
      10, 36);
  SECTION("the gate grows while B is unseen") {
    MultiTracker t = Make();
    const Played p = Play(t, {a, b}, 45);
    const std::vector<Seen> want = {{1, kIn, 1}, {1, kIn, 2}};
    CHECK(Events(p) == want);
    REQUIRE(p.out[40].users.size() == 2);
    CHECK(p.out[40].users[1].matched.has_value());
    CHECK(p.ids.switches() == 0);
  }
  SECTION("with a fixed gate, B comes back as a new user while the old one is held") {
    MultiTracker t = Make({.gate_growth_mm = 0});
    const Played p = Play(t, {a, b}, 45);
    const std::vector<Seen> want = {{1, kIn, 1}, {1, kIn, 2}, {38, kIn, 3}, {39, kOut, 2}};
    CHECK(Events(p) == want);
  }
}

TEST_CASE("the output keeps its invariants on random frames", "[track]") {
  // 0 to 9 detections a frame anywhere in a 4 x 2 x 4 m volume, about a quarter of
  // them doubtful, some frames repeating the last positions shifted a little,
  // through every max_users.
  for (int max_users = 1; max_users <= kMaxTrackedUsers; ++max_users) {
    MultiTracker t = Make({.max_users = max_users, .enter_frames = 1 + max_users % 3, .leave_frames = 2});
    std::set<int> entered, left;
    int last_id = 0;
    uint64_t dropped = 0;
    std::vector<Detection> frame;
    for (int f = 0; f < 400; ++f) {
      INFO("max_users " << max_users << " frame " << f);
      const uint32_t seed = static_cast<uint32_t>(max_users * 1000 + f);
      if (Noise(seed, 0) > 0.2f) {  // a little motion of the same people
        for (Detection& d : frame) {
          const bool doubtful = d.doubtful;
          d = DetectionAt({d.centroid_mm.x + 40 * Noise(seed, 1), 0, d.centroid_mm.z + 10});
          d.doubtful = doubtful;
        }
      } else {
        frame.clear();
        const int n = static_cast<int>(std::lround(4.5f + 4.5f * Noise(seed, 2)));
        for (int i = 0; i < n; ++i) {
          frame.push_back(
              DetectionAt({2000 * Noise(seed, 3 + i), 1000 * Noise(seed, 20 + i), 3000 + 2000 * Noise(seed, 40 + i)}));
          frame.back().doubtful = Noise(seed, 60 + i) > 0.5f;
        }
      }
      const Result<TrackerFrame> out = t.Update(frame);
      REQUIRE(out.ok());
      REQUIRE(out->users.size() <= static_cast<size_t>(max_users));
      bool any_entered = false;
      for (const TrackEvent& e : out->events) {
        if (e.kind == TrackEventKind::kEntered) {
          any_entered = true;
          CHECK(e.user_id == last_id + 1);  // 1, 2, 3, ...: never reused
          last_id = e.user_id;
          entered.insert(e.user_id);
        } else {
          CHECK_FALSE(any_entered);  // kLeft first
          CHECK(entered.count(e.user_id) == 1);
          CHECK(left.insert(e.user_id).second);
        }
      }
      std::set<size_t> matched;
      for (size_t u = 0; u < out->users.size(); ++u) {
        const TrackedUser& user = out->users[u];
        if (u > 0) CHECK(out->users[u - 1].id < user.id);  // by id, each once
        CHECK(entered.count(user.id) == 1);                // announced, now or before
        CHECK(left.count(user.id) == 0);
        CHECK(user.matched.has_value() == (user.frames_unseen == 0));
        if (user.matched) {
          CHECK(*user.matched < frame.size());
          CHECK(matched.insert(*user.matched).second);  // one user per detection
        }
      }
      std::set<uint64_t> user_tracks;
      for (const TrackedUser& user : out->users) user_tracks.insert(user.track);
      size_t ordinary = 0;
      for (size_t i = 0; i < frame.size(); ++i) {
        ordinary += !frame[i].doubtful;
        // A doubtful detection is a user's or nobody's, never a tentative track's.
        if (frame[i].doubtful && out->track_of[i] != 0) CHECK(user_tracks.count(out->track_of[i]) == 1);
      }
      const size_t nearest_kept = std::min(ordinary, static_cast<size_t>(max_users));
      CHECK(out->dropped >= ordinary - nearest_kept);
      CHECK(out->dropped <= ordinary);
      dropped += out->dropped;
      CHECK(t.dropped_total() == dropped);
    }
    CHECK(t.users_announced() == last_id);
    CHECK(last_id > 1);
  }
}
