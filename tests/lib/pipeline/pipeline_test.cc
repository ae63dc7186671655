// The live pipeline on the synthetic performer: a database enrolled in memory from
// rendered motions, then another rendering (another room, other sensor noise) played
// frame by frame as if live.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "lib/descriptor/projection.h"
#include "lib/enroll/enroll.h"
#include "lib/enroll/performer_source.h"
#include "lib/forest/estimate.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/live_skeleton.h"
#include "tests/support/joint_model.h"
#include "tests/support/live_pipeline.h"

using namespace depthcap;

namespace {

constexpr double kFps = 15;  // half the camera rate: half the rendering, same motions

SyntheticRecording Recording(const std::string& motion, uint32_t seed) {
  SyntheticRecording r;
  r.motion = motion;
  r.placement.z_mm = 3000;
  r.fps = kFps;
  r.seed = seed;
  return r;
}

const MotionDatabase& Database() {
  static const MotionDatabase db = [] {
    MotionDatabase out;
    for (const char* name : {"high_wave", "squat", "punch"}) {
      const SyntheticRecording r = Recording(name, 1);
      auto source = OpenSyntheticSource(r);
      REQUIRE(source.ok());
      Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), EnrollOptions{});
      REQUIRE(m.ok());
      out.motions.push_back(std::move(*m));
    }
    out.identity = DatabaseIdentity(out.params, out.motions);
    return out;
  }();
  return db;
}

struct LiveFrame {
  DepthFrame frame;
  Skeleton truth;
};

std::vector<LiveFrame> Live(const std::string& motion, uint32_t seed) {
  auto source = OpenSyntheticSource(Recording(motion, seed));
  REQUIRE(source.ok());
  std::vector<LiveFrame> out;
  LiveFrame f;
  std::optional<Skeleton> truth;
  for (size_t guard = 0; guard < 500 && *(*source)->Next(&f.frame, &truth); ++guard) {
    f.truth = *truth;
    out.push_back(f);
  }
  return out;
}

float MeanJointError(const Skeleton& a, const Skeleton& b) {
  double sum = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 p = a.joints[j].position, q = b.joints[j].position;
    sum += std::sqrt(std::pow(p.x - q.x, 2) + std::pow(p.y - q.y, 2) + std::pow(p.z - q.z, 2));
  }
  return static_cast<float>(sum / kJointCount);
}

ModelOptions Options() {
  ModelOptions o;
  o.features.set = FeatureSet::kShape;
  return o;
}

}  // namespace

TEST_CASE("the pipeline recognises the motion a live performer plays, with bounded joint error", "[pipeline]") {
  const auto model = MatchingModel::Build(Database(), Options());
  REQUIRE_FALSE(model->empty());
  LivePipeline pipeline(PipelineOptions{}, model);
  std::map<std::string, int> actions;
  std::vector<float> errors;
  int entered = 0, present = 0;
  const std::vector<LiveFrame> frames = Live("squat", 7);
  for (const LiveFrame& f : frames) {
    const PipelineOutput out = pipeline.Process(f.frame);
    CHECK(out.frame_number == f.frame.frame_number);
    entered += out.change == PresenceChange::kEntered;
    present += out.user_present;
    if (out.user_present) REQUIRE(out.has_skeleton);
    if (!out.matched) continue;
    ++actions[out.action];
    CHECK(out.progress >= 0.0f);
    CHECK(out.progress < 1.0f);
    CHECK(out.match_confidence >= 0.0f);
    CHECK(out.match_confidence <= 1.0f);
    CHECK(out.match_cost >= 0.0f);
    errors.push_back(MeanJointError(out.skeleton, f.truth));
  }
  CHECK(entered == 1);
  CHECK(present >= static_cast<int>(frames.size()) - 4);
  REQUIRE(errors.size() >= frames.size() / 2);
  const auto best = std::max_element(actions.begin(), actions.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  INFO("matched frames per action: squat " << actions["squat"] << ", high_wave " << actions["high_wave"] << ", punch "
                                           << actions["punch"]);
  CHECK(best->first == "squat");
  CHECK(best->second >= static_cast<int>(errors.size()) * 7 / 10);
  std::sort(errors.begin(), errors.end());
  const float median = errors[errors.size() / 2];
  INFO("mean joint error per frame: median " << median << " mm, worst " << errors.back() << " mm");
  CHECK(median < 120.0f);
}

TEST_CASE("an empty database never matches and the live skeleton is reported", "[pipeline]") {
  for (bool null_model : {false, true}) {
    const auto model = null_model ? nullptr : MatchingModel::Build(MotionDatabase{}, Options());
    LivePipeline pipeline(PipelineOptions{}, model);
    int with_skeleton = 0;
    const std::vector<LiveFrame> frames = Live("punch", 3);
    for (size_t i = 0; i < 8; ++i) {
      const PipelineOutput out = pipeline.Process(frames[i].frame);
      CHECK_FALSE(out.matched);
      with_skeleton += out.has_skeleton;
    }
    CHECK(with_skeleton >= 6);
  }
}

TEST_CASE("frames without a person: no user and no crash, and a user leaves after the hysteresis", "[pipeline]") {
  const auto model = MatchingModel::Build(Database(), Options());
  PipelineOptions options;
  options.leave_frames = 3;
  LivePipeline pipeline(options, model);
  const std::vector<LiveFrame> frames = Live("high_wave", 5);
  for (size_t i = 0; i < 6; ++i) pipeline.Process(frames[i].frame);
  DepthFrame empty(320, 240, Intrinsics::KinectV1(320, 240));
  std::vector<PresenceChange> changes;
  for (int i = 0; i < 4; ++i) {
    const PipelineOutput out = pipeline.Process(empty);
    CHECK_FALSE(out.person_seen);
    if (i < 2) {
      CHECK(out.held);  // the user is still there: their last pose and match, repeated
      CHECK(out.has_skeleton);
    } else {
      CHECK_FALSE(out.matched);
      CHECK_FALSE(out.has_skeleton);
    }
    changes.push_back(out.change);
  }
  CHECK(changes[2] == PresenceChange::kLeft);
  const PipelineOutput none = pipeline.Process(DepthFrame());
  CHECK_FALSE(none.user_present);
  CHECK_FALSE(none.has_skeleton);
}

TEST_CASE("a model swapped between frames takes effect at the next frame", "[pipeline]") {
  const auto full = MatchingModel::Build(Database(), Options());
  MotionDatabase only_wave;
  only_wave.motions.push_back(Database().motions[0]);
  const auto wave = MatchingModel::Build(std::move(only_wave), Options());
  LivePipeline pipeline(PipelineOptions{}, full);
  const std::vector<LiveFrame> frames = Live("squat", 9);
  for (size_t i = 0; i < 10; ++i) pipeline.Process(frames[i].frame);
  pipeline.SetModel(wave);
  CHECK(pipeline.model() == full);  // not before the next frame
  const PipelineOutput out = pipeline.Process(frames[10].frame);
  CHECK(pipeline.model() == wave);
  if (out.matched) CHECK(out.action == "high_wave");
}

TEST_CASE("the same frames give the same outputs, bit for bit", "[pipeline]") {
  const std::vector<LiveFrame> frames = Live("punch", 4);
  std::vector<std::vector<float>> runs[2];
  for (auto& run : runs) {
    LivePipeline pipeline(PipelineOptions{}, MatchingModel::Build(Database(), Options()));
    for (size_t i = 0; i < 12; ++i) {
      const PipelineOutput out = pipeline.Process(frames[i].frame);
      std::vector<float> v{out.progress, out.match_cost, out.match_confidence};
      for (const JointState& j : out.skeleton.joints) v.insert(v.end(), {j.position.x, j.position.y, j.position.z});
      run.push_back(v);
    }
  }
  CHECK(runs[0] == runs[1]);
}

TEST_CASE("with projection terms the live frames' projections are computed and matched", "[pipeline]") {
  ModelOptions with = Options();
  with.features.projection_weight = 2.0;
  for (const Motion& m : Database().motions) {
    for (const MotionFrame& f : m.frames) REQUIRE(f.projection.size() == kProjectionValues);
  }
  MotionDatabase stripped = Database();  // as migrated from schema 3: no projections
  for (Motion& m : stripped.motions) {
    for (MotionFrame& f : m.frames) f.projection.clear();
  }
  // The very rendering the database was enrolled from, played live: with projections
  // on both sides its frames' features equal the database's, and the best match costs
  // nothing; against the stripped database the live projections cost.
  const std::vector<LiveFrame> frames = Live("squat", 1);
  float best[2] = {1e9f, 1e9f};
  int matched[2] = {0, 0}, squats = 0;
  const std::shared_ptr<const MatchingModel> models[2] = {MatchingModel::Build(Database(), with),
                                                          MatchingModel::Build(std::move(stripped), with)};
  for (int i = 0; i < 2; ++i) {
    LivePipeline pipeline(PipelineOptions{}, models[i]);
    for (const LiveFrame& f : frames) {
      const PipelineOutput out = pipeline.Process(f.frame);
      if (!out.matched) continue;
      ++matched[i];
      best[i] = std::min(best[i], out.match_cost);
      if (i == 0) squats += out.action == "squat";
    }
  }
  REQUIRE(matched[0] > 0);
  CHECK(squats >= matched[0] * 7 / 10);
  CHECK(best[0] == 0.0f);
  if (matched[1] > 0) CHECK(best[1] > 0.0f);
}

namespace {

// Database() enrolled again with `joint_model`: the live skeletons are its estimates.
MotionDatabase DatabaseWithJointModel(const forest::Forest& joint_model) {
  MotionDatabase out;
  EnrollOptions options;
  options.joint_model = &joint_model;
  for (const char* name : {"high_wave", "squat", "punch"}) {
    const SyntheticRecording r = Recording(name, 1);
    auto source = OpenSyntheticSource(r);
    REQUIRE(source.ok());
    Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), options);
    REQUIRE(m.ok());
    out.motions.push_back(std::move(*m));
  }
  out.joint_model.forest = std::make_shared<const forest::Forest>(joint_model);
  out.joint_model.sha256 = "test";
  return out;
}

float Median(std::vector<float> v) {
  REQUIRE(!v.empty());
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("a database's joint model makes the live skeleton, where the morphological one did", "[pipeline]") {
  const forest::Forest& joint_model = testing::SmallJointModel();
  MotionDatabase empty;
  empty.joint_model.forest = std::make_shared<const forest::Forest>(joint_model);
  LivePipeline with(PipelineOptions{}, MatchingModel::Build(std::move(empty), Options()));
  LivePipeline without(PipelineOptions{}, nullptr);
  const std::vector<LiveFrame> frames = Live("punch", 3);
  size_t compared = 0, differ = 0;
  for (size_t i = 0; i < 8; ++i) {
    const PipelineOutput a = with.Process(frames[i].frame), b = without.Process(frames[i].frame);
    if (!a.has_skeleton || a.held) continue;
    const Result<Segmentation> person = SegmentPerson(frames[i].frame);
    REQUIRE(person.ok());
    const Result<Skeleton> want = forest::EstimateSkeleton(joint_model, frames[i].frame, person->mask);
    REQUIRE(want.ok());
    for (size_t j = 0; j < kJointCount; ++j) CHECK(a.skeleton.joints[j].position.x == want->joints[j].position.x);
    differ += b.has_skeleton && MeanJointError(a.skeleton, b.skeleton) > 1.0f;
    ++compared;
  }
  CHECK(compared >= 6);
  CHECK(differ == compared);
}

// An older release's database keeps the inference its live skeletons were made by
// (lib/store reads it from the model's format): the daemon runs that one on it.
TEST_CASE("a database of an older inference gets the live skeleton that inference makes", "[pipeline]") {
  const forest::Forest& joint_model = testing::SmallJointModel();
  const auto empty_database = [&](int inference) {
    MotionDatabase empty;
    empty.joint_model.forest = std::make_shared<const forest::Forest>(joint_model);
    empty.joint_model.inference = inference;
    return MatchingModel::Build(std::move(empty), Options());
  };
  LivePipeline older_pipeline(PipelineOptions{}, empty_database(forest::kOldestInference));
  LivePipeline newest_pipeline(PipelineOptions{}, empty_database(forest::kInferenceVersion));
  size_t compared = 0, differ = 0;
  // Recordings where the two inferences place a hand otherwise on some frame with
  // this small model (one frame each on x86-64).
  for (const auto& [motion, seed] : {std::pair{"high_wave", 2u}, std::pair{"high_wave", 3u}, std::pair{"squat", 1u}}) {
    for (const LiveFrame& f : Live(motion, seed)) {
      const PipelineOutput older = older_pipeline.Process(f.frame), newest = newest_pipeline.Process(f.frame);
      if (!older.has_skeleton || older.held || !newest.has_skeleton || newest.held) continue;
      const Result<Segmentation> person = SegmentPerson(f.frame);
      REQUIRE(person.ok());
      for (const auto& [out, inference] :
           {std::pair{&older, forest::kOldestInference}, std::pair{&newest, forest::kInferenceVersion}}) {
        const Result<Skeleton> want =
            forest::EstimateSkeleton(joint_model, f.frame, person->mask, forest::InferenceOptions(inference));
        REQUIRE(want.ok());
        for (size_t j = 0; j < kJointCount; ++j) {
          CHECK(out->skeleton.joints[j].position.x == want->joints[j].position.x);
        }
      }
      differ += MeanJointError(older.skeleton, newest.skeleton) > 0.0f;
      ++compared;
    }
  }
  CHECK(compared >= 60);
  CHECK(differ > 0);
}

// The small model is trained here, on frames the renderer draws a little differently on
// x86-64 and arm64 (its depth, not its masks), so its accuracy differs between them:
// the test asks what holds for any such model. Each motion is recognised, and over
// the three motions' frames the pose is better than the live estimate alone: the
// matching adds to it (on x86-64 median joint errors 30, 22 and 17 mm against the
// estimate's 27, 23 and 72 mm for the squat, punch and wave; the squat alone, where
// the estimate is good, is no test of that).
TEST_CASE("with a joint model in the database and live, the pipeline still recognises the motion", "[pipeline]") {
  const forest::Forest& joint_model = testing::SmallJointModel();
  const auto model = MatchingModel::Build(DatabaseWithJointModel(joint_model), Options());
  std::vector<float> errors, live_errors;
  for (const char* motion : {"squat", "punch", "high_wave"}) {
    LivePipeline pipeline(PipelineOptions{}, model);  // a fresh pipeline per motion, one database
    std::map<std::string, int> actions;
    int matched = 0;
    const std::vector<LiveFrame> frames = Live(motion, 7);
    for (const LiveFrame& f : frames) {
      const PipelineOutput out = pipeline.Process(f.frame);
      if (!out.matched) continue;
      ++matched, ++actions[out.action];
      errors.push_back(MeanJointError(out.skeleton, f.truth));
      const Result<Segmentation> person = SegmentPerson(f.frame);
      REQUIRE(person.ok());
      const Result<Skeleton> live = forest::EstimateSkeleton(joint_model, f.frame, person->mask);
      REQUIRE(live.ok());
      live_errors.push_back(MeanJointError(*live, f.truth));
    }
    INFO(motion << ": recognised on " << actions[motion] << " of " << matched << " matched frames of "
                << frames.size());
    REQUIRE(matched >= static_cast<int>(frames.size()) / 2);
    CHECK(actions[motion] >= matched * 7 / 10);
  }
  INFO("mean joint error per frame, medians: the pose " << Median(errors) << " mm, the live estimate's "
                                                        << Median(live_errors) << " mm");
  CHECK(Median(errors) < Median(live_errors));
}

TEST_CASE("the joint model's pose recipe is used exactly when the database has a joint model", "[pipeline]") {
  const auto learned = MatchingModel::Build(DatabaseWithJointModel(testing::SmallJointModel()), Options());
  const auto plain = MatchingModel::Build(Database(), Options());
  PipelineOptions same, other;
  same.joint_model_pose = same.pose;
  other.joint_model_pose = same.pose;
  other.joint_model_pose.top_motions = 1;  // another recipe: retrieval of the best motion alone
  other.joint_model_pose.nearest_frames = 0;
  other.joint_model_pose.fuse = false;
  const std::vector<LiveFrame> frames = Live("squat", 7);
  for (const auto& model : {learned, plain}) {
    LivePipeline a(same, model), b(other, model);
    size_t matched = 0, differ = 0;
    for (const LiveFrame& f : frames) {
      const PipelineOutput x = a.Process(f.frame), y = b.Process(f.frame);
      if (!x.matched || !y.matched) continue;
      ++matched;
      differ += MeanJointError(x.skeleton, y.skeleton) > 0.5f;
    }
    REQUIRE(matched >= frames.size() / 2);
    INFO((model == learned ? "joint model: " : "morphological: ") << differ << " of " << matched << " differ");
    CHECK((differ > 0) == (model == learned));
  }
}

namespace {

// Database() with every frame's stored skeleton moved root-relatively by `offset`
// at `joint` (the live skeletons of enrollment, and so the matching, unchanged).
MotionDatabase MovedSkeletons(Joint joint, const Point3& offset) {
  MotionDatabase db = Database();
  for (Motion& m : db.motions) {
    for (MotionFrame& f : m.frames) {
      Point3& p = f.skeleton[joint].position;
      p = {p.x + offset.x, p.y + offset.y, p.z + offset.z};
    }
  }
  return db;
}

}  // namespace

TEST_CASE("the live bias is the database's: live joints are fused in its skeletons' definition", "[pipeline]") {
  // Two databases whose stored heads sit 100 mm and 250 mm deeper (and the second 60
  // mm higher) than the skeletons the live frames are measured against: each defines
  // the head otherwise than the live skeleton does.
  const Point3 first{0, 0, 100}, second{0, 60, 250}, apart{0, 60, 150};
  const auto a_model = MatchingModel::Build(MovedSkeletons(Joint::kHead, first), Options());
  const auto b_model = MatchingModel::Build(MovedSkeletons(Joint::kHead, second), Options());
  const size_t head = static_cast<size_t>(Joint::kHead), torso = static_cast<size_t>(Joint::kTorso);
  REQUIRE(a_model->live_bias_frames() > 0);
  CHECK(b_model->live_bias_frames() == a_model->live_bias_frames());
  CHECK(b_model->live_bias()[head].z == Approx(a_model->live_bias()[head].z - apart.z).margin(0.01));
  CHECK(b_model->live_bias()[head].y == Approx(a_model->live_bias()[head].y - apart.y).margin(0.01));
  REQUIRE(DefinesJointsOtherwise(a_model->live_bias()));
  REQUIRE(DefinesJointsOtherwise(b_model->live_bias()));
  // A recipe trusting the live skeleton wholly: the pose is the live skeleton less
  // the database's bias, so the second database moves the output's head by `apart`
  // (with the recipe's own bias it would not move at all).
  PipelineOptions options;
  options.pose.fuse = true;
  options.pose.fusion.max_gap_mm = 1e6f;
  options.pose.fusion.measured.fill(AxisWeights::All(1.0f));
  options.pose.fusion.inferred.fill(AxisWeights::All(1.0f));
  options.pose.smooth_alpha = 1.0f;
  LivePipeline a(options, a_model), b(options, b_model);
  const std::vector<LiveFrame> frames = Live("high_wave", 5);
  size_t compared = 0;
  for (const LiveFrame& f : frames) {
    const PipelineOutput x = a.Process(f.frame), y = b.Process(f.frame);
    REQUIRE(x.matched == y.matched);
    if (!x.matched || x.held) continue;
    const Result<Segmentation> person = SegmentPerson(f.frame);
    REQUIRE(person.ok());
    const Result<Skeleton> live = LiveSkeleton(f.frame, person->mask, nullptr, SkeletonOptions{});
    if (!live.ok() || live->joints[head].confidence <= 0) continue;  // a head not found is not fused
    ++compared;
    auto relative = [&](const Skeleton& s, float Point3::*axis) {
      return s.joints[head].position.*axis - s.joints[torso].position.*axis;
    };
    CHECK(relative(y.skeleton, &Point3::y) - relative(x.skeleton, &Point3::y) == Approx(apart.y).margin(0.5));
    CHECK(relative(y.skeleton, &Point3::z) - relative(x.skeleton, &Point3::z) == Approx(apart.z).margin(0.5));
  }
  CHECK(compared >= frames.size() / 2);
}

TEST_CASE("a database that defines the joints as the live skeleton does gives no live bias", "[pipeline]") {
  const size_t hand = static_cast<size_t>(Joint::kLeftHand), head = static_cast<size_t>(Joint::kHead);
  PipelineOptions options;
  options.pose.fusion.live_bias[hand] = {0, 77, 0};  // a recipe's own bias
  options.joint_model_pose.fusion.live_bias[hand] = {0, 77, 0};
  // The small joint model's offsets from the synthetic performer's exact joints are
  // its own mistakes, a few mm on the trunk: not a definition to remove.
  const auto learned = MatchingModel::Build(DatabaseWithJointModel(testing::SmallJointModel()), Options());
  REQUIRE(learned->live_bias_frames() > 0);
  REQUIRE_FALSE(DefinesJointsOtherwise(learned->live_bias()));
  CHECK(UserPipeline::RecipeFor(options, learned.get()).fusion.live_bias[hand].y == 0);
  // Stored skeletons that are the live ones (enrolled with --skeleton morph): 0 exactly.
  MotionDatabase own = Database();
  for (Motion& m : own.motions) {
    for (MotionFrame& f : m.frames) f.skeleton = f.live;
  }
  const auto same = MatchingModel::Build(std::move(own), Options());
  REQUIRE(same->live_bias_frames() > 0);
  CHECK(same->live_bias()[hand].y == 0);
  CHECK(UserPipeline::RecipeFor(options, same.get()).fusion.live_bias[hand].y == 0);
  // Another definition: the database's offsets.
  const auto moved = MatchingModel::Build(MovedSkeletons(Joint::kHead, {0, 0, 150}), Options());
  CHECK(UserPipeline::RecipeFor(options, moved.get()).fusion.live_bias[head].z == moved->live_bias()[head].z);
  // No live skeletons stored (files before schema 3): the recipe's own.
  MotionDatabase old = Database();
  for (Motion& m : old.motions) {
    for (MotionFrame& f : m.frames) f.has_live = false;
  }
  const auto legacy = MatchingModel::Build(std::move(old), Options());
  CHECK(legacy->live_bias_frames() == 0);
  CHECK(UserPipeline::RecipeFor(options, legacy.get()).fusion.live_bias[hand].y == 77);
}
