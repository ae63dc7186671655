#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <ostream>
#include <vector>

#include "lib/forest/estimate.h"
#include "lib/forest/model_bytes.h"
#include "lib/forest/rng.h"
#include "lib/forest/train.h"
#include "tests/lib/forest/synthetic_frames.h"

namespace depthcap::forest {

// For Catch's messages.
std::ostream& operator<<(std::ostream& out, const IntPoint3& p);
std::ostream& operator<<(std::ostream& out, const IntPoint3& p) {
  return out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
}

namespace {

using testing::RenderFrames;
using testing::SyntheticFrame;

TrainingSet MakeSet(const std::vector<SyntheticFrame>& frames, int pixels, uint64_t seed) {
  TrainingSet set;
  for (size_t i = 0; i < frames.size(); ++i)
    set.AddFrame(frames[i].frame, frames[i].mask, frames[i].truth, pixels, SubSeed(seed, i));
  return set;
}

// Two trees, small enough for a test; the defaults are quick, (12, 40, 8) estimates joints.
TrainOptions SmallOptions(int max_depth = 8, int features = 24, int min_leaf = 10) {
  TrainOptions o;
  o.trees = 2;
  o.max_depth = max_depth;
  o.features = features;
  o.min_leaf = min_leaf;
  return o;
}

double Dist(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

Point3 Rel(const Skeleton& s, size_t j) {
  const Point3 p = s.joints[j].position, r = s[Joint::kTorso].position;
  return {p.x - r.x, p.y - r.y, p.z - r.z};
}

// Mean over frames and the 14 non-root joints of the root-relative distance.
double RootRelativeError(const std::vector<Skeleton>& ours, const std::vector<SyntheticFrame>& truth) {
  double sum = 0;
  long n = 0;
  for (size_t f = 0; f < ours.size(); ++f) {
    for (size_t j = 0; j < kJointCount; ++j) {
      if (j == static_cast<size_t>(Joint::kTorso)) continue;
      sum += Dist(Rel(ours[f], j), Rel(truth[f].truth, j));
      ++n;
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : 0;
}

TEST_CASE("training is deterministic for a seed, whatever the thread count", "[forest][train]") {
  const std::vector<SyntheticFrame> frames = RenderFrames(3, 0, 11);
  const TrainingSet set = MakeSet(frames, 100, 3);
  REQUIRE(set.size() == frames.size() * 100);
  TrainOptions o = SmallOptions();
  const Result<Forest> a = TrainForest(set, o);
  o.threads = 2;
  const Result<Forest> b = TrainForest(set, o);
  o.seed = 2;
  const Result<Forest> c = TrainForest(set, o);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(c.ok());
  CHECK(a->trees[0].nodes.size() > 10);
  CHECK(SerializeForest(*a) == SerializeForest(*b));
  CHECK(SerializeForest(*a) != SerializeForest(*c));
  // The same frames added again with the same seeds: the same pixels.
  const TrainingSet again = MakeSet(frames, 100, 3);
  const Result<Forest> d = TrainForest(again, SmallOptions());
  REQUIRE(d.ok());
  CHECK(SerializeForest(*a) == SerializeForest(*d));
}

TEST_CASE("training refuses bad options and an empty set", "[forest][train]") {
  const TrainingSet empty;
  CHECK(TrainForest(empty, SmallOptions()).status().code() == StatusCode::kInvalidArgument);
  TrainOptions o = SmallOptions();
  o.modes = 5;
  CHECK(CheckTrainOptions(o).message().find("modes") != std::string::npos);
  o = SmallOptions();
  o.trees = 0;
  CHECK(CheckTrainOptions(o).message().find("trees") != std::string::npos);
}

TEST_CASE("a forest trained on synthetic frames beats the mean pose on unseen frames", "[forest][train][estimate]") {
  const std::vector<SyntheticFrame> train = RenderFrames(8, 0, 21);
  const std::vector<SyntheticFrame> test = RenderFrames(3, 0.5, 40);  // other phases, rooms, noise
  const Result<Forest> forest = TrainForest(MakeSet(train, 100, 9), SmallOptions(12, 40, 8));
  REQUIRE(forest.ok());
  // The baseline: the training frames' mean root-relative pose, at the true torso.
  std::array<Point3, kJointCount> mean{};
  for (const SyntheticFrame& f : train) {
    for (size_t j = 0; j < kJointCount; ++j) {
      const Point3 r = Rel(f.truth, j);
      mean[j].x += r.x / static_cast<float>(train.size());
      mean[j].y += r.y / static_cast<float>(train.size());
      mean[j].z += r.z / static_cast<float>(train.size());
    }
  }
  std::vector<Skeleton> ours, baseline;
  long found = 0;
  for (const SyntheticFrame& f : test) {
    const Result<Skeleton> s = EstimateSkeleton(*forest, f.frame, f.mask);
    REQUIRE(s.ok());
    for (const JointState& j : s->joints) found += j.confidence > 0;
    ours.push_back(*s);
    Skeleton b;
    for (size_t j = 0; j < kJointCount; ++j) b.joints[j].position = mean[j];
    baseline.push_back(b);
  }
  const double forest_mm = RootRelativeError(ours, test);
  const double baseline_mm = RootRelativeError(baseline, test);
  INFO("forest " << forest_mm << " mm, mean pose " << baseline_mm << " mm");
  CHECK(found > static_cast<long>(test.size() * kJointCount * 9 / 10));
  CHECK(forest_mm < 0.5 * baseline_mm);
  // The same forest through its bytes: the same skeletons, bit for bit.
  const Result<Forest> loaded = ParseForest(SerializeForest(*forest));
  REQUIRE(loaded.ok());
  for (size_t i = 0; i < test.size(); ++i) {
    const Result<Skeleton> s = EstimateSkeleton(*loaded, test[i].frame, test[i].mask);
    REQUIRE(s.ok());
    for (size_t j = 0; j < kJointCount; ++j) {
      CHECK(s->joints[j].position.x == ours[i].joints[j].position.x);
      CHECK(s->joints[j].position.y == ours[i].joints[j].position.y);
      CHECK(s->joints[j].position.z == ours[i].joints[j].position.z);
    }
  }
}

TEST_CASE("a forest trained on people at 2.5 m poses them as well at 3 and 3.6 m", "[forest][train][estimate]") {
  // The features read a probe off the person as a step behind the pixel itself, so
  // leaving the body means the same at any depth (features.h); with a fixed far
  // depth instead (10000 mm), this test measured 57 mm at 2.5 m, 203 at 3 m, 205 at 3.6 m.
  const std::vector<SyntheticFrame> train = RenderFrames(8, 0, 21);
  const Result<Forest> forest = TrainForest(MakeSet(train, 100, 9), SmallOptions(12, 40, 8));
  REQUIRE(forest.ok());
  auto error_at = [&](double z_mm) {
    const std::vector<SyntheticFrame> test = RenderFrames(3, 0.5, 40, z_mm);
    std::vector<Skeleton> ours;
    for (const SyntheticFrame& f : test) {
      const Result<Skeleton> s = EstimateSkeleton(*forest, f.frame, f.mask);
      REQUIRE(s.ok());
      ours.push_back(*s);
    }
    return RootRelativeError(ours, test);
  };
  // (Nearer than 2.5 m the performer's feet or head leave the 320x240 image.)
  const double trained = error_at(2500), far = error_at(3000), farther = error_at(3600);
  INFO("root-relative error at 2.5 m " << trained << " mm, 3 m " << far << " mm, 3.6 m " << farther << " mm");
  CHECK(far < 1.2 * trained);
  CHECK(farther < 1.2 * trained);
}

TEST_CASE("a mirrored frame swaps the sides and negates X, and mirrors back", "[forest][train]") {
  CHECK(MirrorJoint(Joint::kHead) == Joint::kHead);
  CHECK(MirrorJoint(Joint::kTorso) == Joint::kTorso);
  CHECK(MirrorJoint(Joint::kLeftHand) == Joint::kRightHand);
  CHECK(MirrorJoint(Joint::kRightShoulder) == Joint::kLeftShoulder);
  CHECK(MirrorJoint(Joint::kLeftKnee) == Joint::kRightKnee);
  CHECK(MirrorJoint(Joint::kRightFoot) == Joint::kLeftFoot);
  const std::vector<SyntheticFrame> frames = RenderFrames(1, 0.3, 5);
  REQUIRE(!frames.empty());
  const SyntheticFrame& f = frames[0];
  const MirroredFrame m = MirrorFrame(f.frame, f.mask, f.truth);
  const int w = f.frame.width;
  CHECK(m.frame.at(0, 100) == f.frame.at(w - 1, 100));
  CHECK(m.mask.count() == f.mask.count());
  CHECK(m.frame.intrinsics.cx == static_cast<double>(w - 1) - f.frame.intrinsics.cx);
  // Every pixel's 3D point is the original's with X negated.
  const FixedCamera a(f.frame.intrinsics), b(m.frame.intrinsics);
  for (int u = 0; u < w; u += 37) {
    const IntPoint3 p = a.Lift(u, 50, 2500), q = b.Lift(w - 1 - u, 50, 2500);
    CHECK(std::abs(p.x + q.x) <= 1);
    CHECK(p.y == q.y);
  }
  // The mirrored left hand is the original right hand, X negated, on the mirrored pixel.
  const JointState& ml = m.truth[Joint::kLeftHand];
  const JointState& r = f.truth[Joint::kRightHand];
  CHECK(ml.position.x == -r.position.x);
  CHECK(ml.position.y == r.position.y);
  CHECK(std::abs(Project(m.frame.intrinsics, ml.position).u -
                 (static_cast<float>(w - 1) - Project(f.frame.intrinsics, r.position).u)) < 0.01f);
  // Twice: the original.
  const MirroredFrame back = MirrorFrame(m.frame, m.mask, m.truth);
  CHECK(back.frame.depth_mm == f.frame.depth_mm);
  CHECK(back.mask.data == f.mask.data);
  CHECK(back.frame.intrinsics.cx == f.frame.intrinsics.cx);
  for (size_t j = 0; j < kJointCount; ++j) CHECK(back.truth.joints[j].position.x == f.truth.joints[j].position.x);
  // Its training pixels' offsets are the original's with X negated and sides swapped.
  TrainingSet one, other;
  REQUIRE(one.AddFrame(f.frame, f.mask, f.truth, 1000000, 7) > 0);
  REQUIRE(other.AddFrame(m.frame, m.mask, m.truth, 1000000, 7) == one.size());
  const TrainingSet::Sample& s0 = one.sample(0);
  bool matched = false;
  for (size_t i = 0; i < other.size() && !matched; ++i) {
    const TrainingSet::Sample& s1 = other.sample(i);
    if (s1.u != w - 1 - s0.u || s1.v != s0.v) continue;
    matched = true;
    const size_t lh = static_cast<size_t>(Joint::kLeftHand), rh = static_cast<size_t>(Joint::kRightHand);
    CHECK(std::abs(other.offsets(i)[3 * lh] + one.offsets(0)[3 * rh]) <= 2);
    CHECK(std::abs(other.offsets(i)[3 * lh + 1] - one.offsets(0)[3 * rh + 1]) <= 1);
    CHECK(other.offsets(i)[3 * lh + 2] == one.offsets(0)[3 * rh + 2]);
  }
  CHECK(matched);
}

TEST_CASE("the estimator refuses an empty mask and a mask of another size", "[forest][estimate]") {
  Forest f;
  f.trees.resize(1);
  f.trees[0].leaf_begin = {0, 0};  // one leaf, no vote
  DepthFrame frame(32, 24, Intrinsics::KinectV1(32, 24));
  CHECK(EstimateSkeleton(f, frame, Mask(32, 24)).status().code() == StatusCode::kNotFound);
  CHECK(EstimateSkeleton(f, frame, Mask(16, 24)).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("the fixed-point camera lifts pixels as the float pinhole does, to a mm", "[forest][estimate]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  const FixedCamera cam(k);
  for (int v = 0; v < 240; v += 17) {
    for (int u = 0; u < 320; u += 13) {
      for (int32_t z : {500, 2871, 7999}) {
        const Point3 f = Unproject(k, static_cast<float>(u), static_cast<float>(v), static_cast<float>(z));
        const IntPoint3 p = cam.Lift(u, v, z);
        CHECK(std::abs(static_cast<double>(p.x) - f.x) <= 1.0);
        CHECK(std::abs(static_cast<double>(p.y) - f.y) <= 1.0);
        CHECK(p.z == z);
      }
    }
  }
}

// A one-leaf forest holding `votes`, and a frame whose only person pixel is (16, 12)
// at 2000 mm: each joint's votes are that pixel's 3D point plus the leaf's offsets.
struct OnePixel {
  Forest forest;
  DepthFrame frame{32, 24, Intrinsics::KinectV1(32, 24)};
  Mask mask{32, 24};
  IntPoint3 p;

  explicit OnePixel(std::vector<Vote> votes) {
    forest.trees.resize(1);
    forest.trees[0].votes = std::move(votes);
    forest.trees[0].leaf_begin = {0, static_cast<uint32_t>(forest.trees[0].votes.size())};
    frame.at(16, 12) = 2000;
    mask.at(16, 12) = 1;
    p = FixedCamera(frame.intrinsics).Lift(16, 12, 2000);
  }
  // Where `j` lands, offset from the pixel's point; confidence in *c.
  IntPoint3 At(const EstimatorOptions& o, Joint j, float* c = nullptr) const {
    const Result<Skeleton> s = EstimateSkeleton(forest, frame, mask, o);
    REQUIRE(s.ok());
    const JointState& js = (*s)[j];
    if (c != nullptr) *c = js.confidence;
    return {static_cast<int32_t>(js.position.x) - p.x, static_cast<int32_t>(js.position.y) - p.y,
            static_cast<int32_t>(js.position.z) - p.z};
  }
};

// One radius for every joint, no bone bound, one mean shift per joint.
EstimatorOptions Plain() {
  EstimatorOptions o;
  o.vote_radius_mm = 300;
  o.joint_vote_radius_mm.fill(0);
  o.max_bone_mm.fill(0);
  o.candidates = 1;
  return o;
}

uint8_t J(Joint j) { return static_cast<uint8_t>(j); }

TEST_CASE("a joint's own vote radius drops its longer votes only", "[forest][estimate]") {
  const OnePixel one({{0, 0, 120, J(Joint::kHead), 200}, {0, 0, 250, J(Joint::kLeftHand), 200}});
  EstimatorOptions o = Plain();
  float c = 0;
  CHECK(one.At(o, Joint::kLeftHand, &c) == IntPoint3{0, 0, 250});
  CHECK(c == 1.0f);
  o.joint_vote_radius_mm[static_cast<size_t>(Joint::kLeftHand)] = 200;
  one.At(o, Joint::kLeftHand, &c);
  CHECK(c == 0.0f);  // no vote left: not found
  CHECK(one.At(o, Joint::kHead, &c) == IntPoint3{0, 0, 120});
  CHECK(c == 1.0f);
  o.vote_radius_mm = 100;  // the head's radius is the general one
  one.At(o, Joint::kHead, &c);
  CHECK(c == 0.0f);
}

TEST_CASE("a bone bound picks the mode near the parent, else pulls the best to it", "[forest][estimate]") {
  // The left elbow at the pixel; the left hand's heavier mode 1000 mm below it, a
  // lighter one 300 mm above.
  const OnePixel one({{0, 0, 0, J(Joint::kLeftElbow), 200},
                      {0, -1000, 0, J(Joint::kLeftHand), 200},
                      {0, 300, 0, J(Joint::kLeftHand), 100}});
  const size_t hand = static_cast<size_t>(Joint::kLeftHand);
  EstimatorOptions o = Plain();
  o.vote_radius_mm = 2000;  // the offsets are longer than the default's
  CHECK(one.At(o, Joint::kLeftElbow) == IntPoint3{0, 0, 0});
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -1000, 0});  // the heaviest seed cell
  o.candidates = 2;
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -1000, 0});  // no bound: the best supported
  o.max_bone_mm[hand] = 420;
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, 300, 0});  // the mode within the bound
  o.candidates = 1;
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -420, 0});  // the only mode, pulled in
  o.candidates = 2;
  o.max_bone_mm[hand] = 200;
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -200, 0});  // none within: the best, pulled
  // A bound on a joint whose parent has no vote does nothing.
  const OnePixel no_elbow({{0, -1000, 0, J(Joint::kLeftHand), 200}, {0, 300, 0, J(Joint::kLeftHand), 100}});
  o.max_bone_mm[hand] = 420;
  CHECK(no_elbow.At(o, Joint::kLeftHand) == IntPoint3{0, -1000, 0});
}

TEST_CASE("the front points are the person's nearest, ahead of the torso and apart", "[forest][estimate]") {
  const std::vector<IntPoint3> points{{0, 0, 1100}, {500, 0, 1100}, {100, 0, 1050},
                                      {0, 0, 1000}, {0, 150, 1020}, {-900, 0, 1900}};
  const IntPoint3 torso{0, 0, 2000};
  FrontCue cue;
  cue.points = 2;
  // {0,0,1000} first; {0,150,1020} and {100,0,1050} lie within 200 mm of it; of the two
  // at 1100 the earlier is too near as well, the later is taken.
  CHECK(FrontPoints(points, torso, cue) == std::vector<IntPoint3>{{0, 0, 1000}, {500, 0, 1100}});
  cue.points = 5;  // {-900,0,1900} is only 100 mm ahead of the torso
  CHECK(FrontPoints(points, torso, cue) == std::vector<IntPoint3>{{0, 0, 1000}, {500, 0, 1100}});
  cue.min_ahead_mm = 80;
  CHECK(FrontPoints(points, torso, cue).size() == 3);
  cue.min_ahead_mm = 950;  // only points at most 1050 mm deep
  CHECK(FrontPoints(points, torso, cue) == std::vector<IntPoint3>{{0, 0, 1000}});
  cue.min_ahead_mm = 150;
  cue.separation_mm = 10;
  CHECK(FrontPoints(points, torso, cue) ==
        std::vector<IntPoint3>{{0, 0, 1000}, {0, 150, 1020}, {100, 0, 1050}, {0, 0, 1100}, {500, 0, 1100}});
  cue.points = 0;
  CHECK(FrontPoints(points, torso, cue).empty());
  CHECK(FrontPoints({}, torso, FrontCue{}).empty());
}

TEST_CASE("a hand's candidate at the person's front point outweighs a hanging one", "[forest][estimate]") {
  // The pixel is 300 mm nearer than the torso: a front point. The left hand's heavier
  // mode hangs 600 mm below it, a lighter one is 50 mm behind the pixel; both lie
  // within the hand's bound of the elbow.
  const OnePixel one({{0, 0, 300, J(Joint::kTorso), 200},
                      {0, -300, 150, J(Joint::kLeftElbow), 200},
                      {0, -600, 300, J(Joint::kLeftHand), 200},
                      {0, 0, 50, J(Joint::kLeftHand), 100}});
  EstimatorOptions o = Plain();
  o.vote_radius_mm = 2000;
  o.candidates = 2;
  o.max_bone_mm[static_cast<size_t>(Joint::kLeftHand)] = 420;
  REQUIRE(one.At(o, Joint::kTorso) == IntPoint3{0, 0, 300});
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, 0, 50});  // 100 x 4 against 200
  o.front.support_factor = 2;                                 // 200 against 200: the first
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -600, 300});
  o.front.support_factor = 4;
  o.front.radius_mm = 40;  // the light mode is 50 mm from the point
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -600, 300});
  o.front.radius_mm = 150;
  o.front.min_ahead_mm = 301;  // no point is that far ahead of the torso
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -600, 300});
  o.front.min_ahead_mm = 150;
  o.front.joints.fill(false);
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -600, 300});
  o.front.joints = kDefaultFrontCueJoints;
  o.front.points = 0;
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -600, 300});
  // Without a bound the hand has one candidate: the cue has nothing to choose.
  o.front.points = 2;
  o.max_bone_mm.fill(0);
  CHECK(one.At(o, Joint::kLeftHand) == IntPoint3{0, -600, 300});
}

TEST_CASE("inference 2 is today's inference without the front cue", "[forest][estimate]") {
  CHECK(InferenceOptions(kInferenceVersion) == EstimatorOptions{});
  EstimatorOptions two = InferenceOptions(2);
  CHECK(two.front.points == 0);
  two.front.points = EstimatorOptions{}.front.points;
  CHECK(two == EstimatorOptions{});
  // On the front point's frame above, each inference places the hand its own way.
  const OnePixel one({{0, 0, 300, J(Joint::kTorso), 200},
                      {0, -300, 150, J(Joint::kLeftElbow), 200},
                      {0, -600, 300, J(Joint::kLeftHand), 200},
                      {0, 0, 50, J(Joint::kLeftHand), 100}});
  for (int inference = kOldestInference; inference <= kInferenceVersion; ++inference) {
    EstimatorOptions o = InferenceOptions(inference);
    o.vote_radius_mm = 2000;
    o.joint_vote_radius_mm.fill(0);
    o.candidates = 2;
    INFO("inference " << inference);
    CHECK(one.At(o, Joint::kLeftHand) == (inference >= 3 ? IntPoint3{0, 0, 50} : IntPoint3{0, -600, 300}));
  }
}

TEST_CASE("every joint's bone parent comes before it", "[forest][estimate]") {
  for (size_t j = 0; j < kJointCount; ++j) CHECK(static_cast<size_t>(BoneParent(static_cast<Joint>(j))) <= j);
  CHECK(BoneParent(Joint::kRightHand) == Joint::kRightElbow);
  CHECK(BoneParent(Joint::kLeftFoot) == Joint::kLeftKnee);
  CHECK(BoneParent(Joint::kTorso) == Joint::kTorso);
}

TEST_CASE("the vote stride keeps about the target pixel count", "[forest][estimate]") {
  CHECK(VoteStride(100, 400) == 1);
  CHECK(VoteStride(400, 400) == 1);
  CHECK(VoteStride(401, 400) == 2);
  CHECK(VoteStride(3600, 400) == 3);
  CHECK(VoteStride(3601, 400) == 4);
}

}  // namespace
}  // namespace depthcap::forest
