// The multi-user pipeline's bookkeeping on frames of one synthetic performer: user ids,
// enter/leave events, the held output, and LivePipeline's outputs bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "lib/enroll/enroll.h"
#include "lib/enroll/performer_source.h"
#include "lib/performer/render.h"
#include "lib/pipeline/multi_pipeline.h"
#include "lib/synth/room.h"
#include "tests/support/live_pipeline.h"

using namespace depthcap;

namespace {

SyntheticRecording Recording(const std::string& motion, uint32_t seed) {
  SyntheticRecording r;
  r.motion = motion;
  r.placement.z_mm = 3000;
  r.fps = 15;
  r.seed = seed;
  return r;
}

std::shared_ptr<const MatchingModel> Model() {
  static const std::shared_ptr<const MatchingModel> model = [] {
    MotionDatabase db;
    for (const char* name : {"high_wave", "squat"}) {
      const SyntheticRecording r = Recording(name, 1);
      auto source = OpenSyntheticSource(r);
      REQUIRE(source.ok());
      Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), EnrollOptions{});
      REQUIRE(m.ok());
      db.motions.push_back(std::move(*m));
    }
    db.identity = DatabaseIdentity(db.params, db.motions);
    ModelOptions o;
    o.features.set = FeatureSet::kShape;
    return MatchingModel::Build(std::move(db), o);
  }();
  return model;
}

std::vector<DepthFrame> Live(const std::string& motion, uint32_t seed, int width = 320, int height = 240) {
  SyntheticRecording r = Recording(motion, seed);
  r.width = width;
  r.height = height;
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  std::vector<DepthFrame> out;
  DepthFrame f;
  std::optional<Skeleton> truth;
  for (size_t guard = 0; guard < 500 && *(*source)->Next(&f, &truth); ++guard) out.push_back(f);
  return out;
}

// `frames` with frames [from, from + gap) replaced by empty ones (the person gone),
// frame numbers and times kept.
std::vector<DepthFrame> WithGap(std::vector<DepthFrame> frames, size_t from, size_t gap) {
  for (size_t i = from; i < from + gap && i < frames.size(); ++i) {
    DepthFrame empty(frames[i].width, frames[i].height, frames[i].intrinsics);
    empty.frame_number = frames[i].frame_number;
    empty.capture_time_us = frames[i].capture_time_us;
    frames[i] = std::move(empty);
  }
  return frames;
}

// The largest step of the segmented person between consecutive sightings (centroid x,
// y and median depth, mm): where segmentation jumps farther than the tracker's gate
// (500 mm) from one frame to the next (to another region of the room), the tracker
// takes the jump for another person and LivePipeline does not.
double LargestStep(const std::vector<DepthFrame>& frames) {
  double largest = 0;
  std::optional<Point3> last;
  for (const DepthFrame& f : frames) {
    const FoundPeople found = FindPeople(f, SegmenterOptions{}, 1);
    if (found.people.empty()) continue;
    const PersonStats& s = found.people[0].stats;
    const Point3 p{s.centroid_mm.x, s.centroid_mm.y, static_cast<float>(s.median_depth_mm)};
    if (last) {
      largest = std::max(largest, std::hypot(double{p.x - last->x}, double{p.y - last->y}, double{p.z - last->z}));
    }
    last = p;
  }
  return largest;
}

bool SameBits(const Skeleton& a, const Skeleton& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Field by field, the skeleton bit for bit.
void CheckSame(const PipelineOutput& a, const PipelineOutput& b) {
  CHECK(a.frame_number == b.frame_number);
  CHECK(a.capture_time_us == b.capture_time_us);
  CHECK(a.person_seen == b.person_seen);
  CHECK(a.user_present == b.user_present);
  CHECK(a.change == b.change);
  CHECK(a.has_skeleton == b.has_skeleton);
  CHECK(a.held == b.held);
  if (a.has_skeleton && b.has_skeleton) CHECK(SameBits(a.skeleton, b.skeleton));
  CHECK(a.matched == b.matched);
  CHECK(a.motion_name == b.motion_name);
  CHECK(a.action == b.action);
  CHECK(std::memcmp(&a.progress, &b.progress, sizeof(float)) == 0);
  CHECK(std::memcmp(&a.match_cost, &b.match_cost, sizeof(float)) == 0);
  CHECK(std::memcmp(&a.match_confidence, &b.match_confidence, sizeof(float)) == 0);
}

}  // namespace

TEST_CASE("multi pipeline: one person keeps user id 1, entering once", "[multi_pipeline]") {
  MultiPipeline pipeline(PipelineOptions{}, 4, Model());
  const std::vector<DepthFrame> frames = Live("squat", 7);
  REQUIRE(frames.size() >= 20);
  int entered = 0, matched = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const MultiOutput out = pipeline.Process(frames[i]);
    CHECK(out.frame_number == frames[i].frame_number);
    CHECK(out.dropped == 0);
    if (i == 0) {
      CHECK(out.users.empty());  // seen once: not announced yet
      CHECK(out.people_seen == 1);
      continue;
    }
    REQUIRE(out.users.size() == 1);
    const UserOutput& u = out.users[0];
    CHECK(u.user_id == 1);
    CHECK(u.frame.user_present);
    CHECK(u.frame.has_skeleton);
    CHECK(u.frame.change == (i == 1 ? PresenceChange::kEntered : PresenceChange::kNone));
    entered += u.frame.change == PresenceChange::kEntered;
    matched += u.frame.matched;
  }
  CHECK(entered == 1);
  CHECK(matched > 0);
  CHECK(pipeline.dropped_total() == 0);
}

TEST_CASE("multi pipeline: a person leaving and coming back is user 2", "[multi_pipeline]") {
  PipelineOptions options;  // enter 2, leave 5
  // The gap empties the view while the person stands mid-view: a vanished person,
  // here lost after leave_frames too (the default hold is the next test's).
  options.vanished_leave_frames = options.leave_frames;
  MultiPipeline pipeline(options, 4, Model());
  const std::vector<DepthFrame> frames = WithGap(Live("high_wave", 5), 10, 8);
  REQUIRE(frames.size() >= 24);
  std::vector<std::pair<size_t, int>> entered, left;  // (frame index, user id)
  for (size_t i = 0; i < 24; ++i) {
    const MultiOutput out = pipeline.Process(frames[i]);
    for (const UserOutput& u : out.users) {
      if (u.frame.change == PresenceChange::kEntered) entered.emplace_back(i, u.user_id);
      if (u.frame.change == PresenceChange::kLeft) {
        left.emplace_back(i, u.user_id);
        CHECK_FALSE(u.frame.user_present);
        CHECK_FALSE(u.frame.has_skeleton);
      }
      if (i >= 10 && i < 14) {  // missed, not yet lost: the last pose and match, held
        CHECK(u.user_id == 1);
        CHECK(u.frame.held);
        CHECK(u.frame.has_skeleton);
        CHECK_FALSE(u.frame.person_seen);
      }
    }
    CHECK(out.present_users() == ((i >= 1 && i < 14) || i >= 19 ? 1u : 0u));
  }
  CHECK(entered == std::vector<std::pair<size_t, int>>{{1, 1}, {19, 2}});
  CHECK(left == std::vector<std::pair<size_t, int>>{{14, 1}});
}

TEST_CASE("multi pipeline: a person missed mid-view is held as the same user", "[multi_pipeline]") {
  const PipelineOptions options;  // leave 5, vanished 15
  MultiPipeline pipeline(options, 4, Model());
  const std::vector<DepthFrame> frames = WithGap(Live("high_wave", 5), 10, 8);
  REQUIRE(frames.size() >= 24);
  for (size_t i = 0; i < 24; ++i) {
    INFO("frame " << i);
    const MultiOutput out = pipeline.Process(frames[i]);
    if (i == 0) continue;
    REQUIRE(out.users.size() == 1);
    const UserOutput& u = out.users[0];
    CHECK(u.user_id == 1);
    CHECK(u.frame.change == (i == 1 ? PresenceChange::kEntered : PresenceChange::kNone));
    CHECK(u.frame.user_present);
    CHECK(u.frame.held == (i >= 10 && i < 18));  // missed: the last pose, held
    CHECK(u.frame.person_seen == !(i >= 10 && i < 18));
  }
}

TEST_CASE("multi pipeline: with one person, LivePipeline's outputs bit for bit", "[multi_pipeline]") {
  const auto model = Model();
  PipelineOptions options;
  options.leave_frames = 3;
  options.vanished_leave_frames = 3;  // LivePipeline has one rule for every miss
  for (const auto& [motion, seed] : {std::pair{"squat", 11}, std::pair{"high_wave", 12}, std::pair{"punch", 13}}) {
    INFO(motion << " seed " << seed);
    // Leaves (3 frames gone), misses one frame (held), misses two more, re-enters.
    std::vector<DepthFrame> frames = WithGap(WithGap(WithGap(Live(motion, seed), 12, 4), 22, 1), 28, 2);
    REQUIRE(LargestStep(frames) < 400.0);  // one person, segmented as one all along
    LivePipeline live(options, model);
    MultiPipeline multi(options, 4, model);
    int users = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      INFO("frame " << i);
      if (i == 25) {  // a model swap on the way: both reset the window
        live.SetModel(model);
        multi.SetModel(model);
      }
      const PipelineOutput a = live.Process(frames[i]);
      const MultiOutput b = multi.Process(frames[i]);
      CHECK(b.people_seen == (a.person_seen ? 1u : 0u));
      if (!a.user_present && a.change != PresenceChange::kLeft) {
        CHECK(b.users.empty());
        continue;
      }
      REQUIRE(b.users.size() == 1);
      CheckSame(a, b.users[0].frame);
      users = std::max(users, b.users[0].user_id);
    }
    CHECK(users == 2);  // the re-entry after the first gap is a new user
  }
}

TEST_CASE("multi pipeline: a 640x480 frame is processed as its halved frame", "[multi_pipeline]") {
  const auto model = Model();
  const std::vector<DepthFrame> frames = Live("high_wave", 21, 640, 480);
  REQUIRE(frames.size() > 20);
  REQUIRE(frames[0].width == 640);
  MultiPipeline camera(PipelineOptions{}, 4, model), halved(PipelineOptions{}, 4, model);
  size_t with_user = 0;
  for (size_t i = 0; i < 20; ++i) {
    INFO("frame " << i);
    const MultiOutput a = camera.Process(frames[i]);
    const MultiOutput b = halved.Process(HalveResolution(frames[i]));
    CHECK(a.people_seen == b.people_seen);
    REQUIRE(a.users.size() == b.users.size());
    for (size_t u = 0; u < a.users.size(); ++u) {
      CHECK(a.users[u].user_id == b.users[u].user_id);
      CheckSame(a.users[u].frame, b.users[u].frame);
      with_user += a.users[u].frame.has_skeleton ? 1 : 0;
    }
  }
  CHECK(with_user >= 15);  // the performer is followed, not just two empty streams
}

TEST_CASE("multi pipeline: max_users is kept within 1..6", "[multi_pipeline]") {
  CHECK(MultiPipeline(PipelineOptions{}, 0, nullptr).max_users() == 1);
  CHECK(MultiPipeline(PipelineOptions{}, 4, nullptr).max_users() == 4);
  CHECK(MultiPipeline(PipelineOptions{}, 9, nullptr).max_users() == kMaxTrackedUsers);
}

TEST_CASE("multi pipeline: frames without anyone give no user and no crash", "[multi_pipeline]") {
  MultiPipeline pipeline(PipelineOptions{}, 2, nullptr);
  for (const DepthFrame& f : {DepthFrame(), DepthFrame(320, 240, Intrinsics::KinectV1(320, 240))}) {
    const MultiOutput out = pipeline.Process(f);
    CHECK(out.users.empty());
    CHECK(out.people_seen == 0);
  }
}

TEST_CASE("multi pipeline: the people finder gives SegmentPerson's person, at most one", "[multi_pipeline]") {
  const std::vector<DepthFrame> frames = Live("squat", 3);
  const FoundPeople found = FindPeople(frames[0], SegmenterOptions{}, 4);
  REQUIRE(found.people.size() == 1);
  CHECK(found.dropped == 0);
  const Result<Segmentation> one = SegmentPerson(frames[0]);
  REQUIRE(one.ok());
  CHECK(found.people[0].stats.pixel_count == one->stats.pixel_count);
  CHECK(FindPeople(DepthFrame(), SegmenterOptions{}, 4).people.empty());
}

namespace {

// SegmentPerson's person, and (while `*twin` says so) a second one beside it, 1.5 m to
// its left and `behind_mm` farther: the same pixels under other PersonStats. Nearest
// first, at most max_people; the others dropped.
PeopleFinder Twins(const bool* twin, float behind_mm) {
  return [twin, behind_mm](const DepthFrame& frame, const SegmenterOptions& options, int max_people) {
    FoundPeople found = FindPeople(frame, options, max_people);
    if (found.people.empty() || !*twin) return found;
    FoundPerson other = found.people[0];
    // 1.5 m to the left at about 2.5 m depth: at the image's left edge, so that
    // when it is gone it has walked out of view.
    other.stats.min_u = 0;
    other.stats.max_u = std::max(0, other.stats.max_u - 171);
    other.stats.centroid_mm.x -= 1500.0f;
    other.stats.centroid_mm.z += behind_mm;
    other.stats.median_depth_mm = static_cast<uint16_t>(other.stats.median_depth_mm + behind_mm);
    found.people.push_back(std::move(other));
    if (found.people.size() > static_cast<size_t>(max_people)) {
      found.dropped = found.people.size() - static_cast<size_t>(max_people);
      found.people.resize(static_cast<size_t>(max_people));
    }
    return found;
  };
}

}  // namespace

TEST_CASE("multi pipeline: two people are two users, each with its own state", "[multi_pipeline]") {
  const auto model = Model();
  const std::vector<DepthFrame> frames = Live("squat", 11);
  REQUIRE(frames.size() >= 30);
  bool twin = true;
  MultiPipeline two(PipelineOptions{}, 4, model, Twins(&twin, 300.0f));
  LivePipeline alone(PipelineOptions{}, model);  // the nearer one, by itself
  std::vector<std::pair<size_t, int>> entered, left;
  for (size_t i = 0; i < 30; ++i) {
    INFO("frame " << i);
    twin = i < 20;  // the one behind walks out after frame 19
    const MultiOutput out = two.Process(frames[i]);
    const PipelineOutput one = alone.Process(frames[i]);
    CHECK(out.people_seen == (twin ? 2u : 1u));
    CHECK(out.dropped == 0);
    for (const UserOutput& u : out.users) {
      if (u.frame.change == PresenceChange::kEntered) entered.emplace_back(i, u.user_id);
      if (u.frame.change == PresenceChange::kLeft) left.emplace_back(i, u.user_id);
    }
    if (i == 0) continue;
    REQUIRE_FALSE(out.users.empty());
    REQUIRE(out.users[0].user_id == 1);                      // the nearer one: found first, announced first
    CheckSame(one, out.users[0].frame);                      // untouched by the other's frames
    CHECK(out.users[0].person == std::optional<size_t>(0));  // the finder's nearest
    if (i >= 20 && i < 24) {                                 // the one behind, gone, is missed until it leaves
      REQUIRE(out.users.size() == 2);
      CHECK_FALSE(out.users[1].person.has_value());
    }
    if (i < 20) {
      REQUIRE(out.users.size() == 2);
      CHECK(out.users[1].person == std::optional<size_t>(1));
      CHECK(out.users[1].user_id == 2);
      CHECK(out.users[1].frame.user_present);
      CHECK(out.users[1].frame.has_skeleton);
      CHECK(out.present_users() == 2);
    }
  }
  CHECK(entered == std::vector<std::pair<size_t, int>>{{1, 1}, {1, 2}});
  CHECK(left == std::vector<std::pair<size_t, int>>{{24, 2}});  // the 5th frame without it
  CHECK(two.dropped_total() == 0);
}

TEST_CASE("multi pipeline: beyond max_users the farther people are dropped and counted", "[multi_pipeline]") {
  const std::vector<DepthFrame> frames = Live("squat", 11);
  bool twin = true;
  MultiPipeline one(PipelineOptions{}, 1, Model(), Twins(&twin, 300.0f));
  for (size_t i = 0; i < 10; ++i) {
    const MultiOutput out = one.Process(frames[i]);
    CHECK(out.people_seen == 1);
    CHECK(out.dropped == 1);
    if (i > 0) {
      REQUIRE(out.users.size() == 1);
      CHECK(out.users[0].user_id == 1);
    }
  }
  CHECK(one.dropped_total() == 10);
}

TEST_CASE("multi pipeline: the learned room sees nobody while learning, then the person", "[multi_pipeline]") {
  const SyntheticRecording r = Recording("squat", 7);
  const PerformerRenderer renderer(RandomRoom(r.seed, r.placement.x_mm, r.placement.z_mm), 320, 240);
  const std::vector<DepthFrame> frames = Live("squat", 7);
  REQUIRE(frames.size() >= 20);
  PipelineOptions options;
  options.background.learn_frames = 3;
  SECTION("learned empty: the person is a user from their second frame, as without it") {
    MultiPipeline pipeline(options, 4, Model());
    for (uint32_t i = 0; i < 3; ++i) {
      const MultiOutput out = pipeline.Process(renderer.RenderPeople({}, FrameSeed(99, i)).frame);
      CHECK(out.people_seen == 0);
      CHECK(out.users.empty());
    }
    int matched = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      const MultiOutput out = pipeline.Process(frames[i]);
      CHECK(out.people_seen == 1);
      if (i == 0) continue;
      REQUIRE(out.users.size() == 1);
      CHECK(out.users[0].user_id == 1);
      CHECK(out.users[0].frame.change == (i == 1 ? PresenceChange::kEntered : PresenceChange::kNone));
      matched += out.users[0].frame.matched;
    }
    CHECK(matched > 0);
  }
  SECTION("learned with the person in view: nobody while learning") {
    MultiPipeline pipeline(options, 4, Model());
    for (size_t i = 0; i < 3; ++i) CHECK(pipeline.Process(frames[i]).people_seen == 0);
  }
}
