// The pose steps tried and not taken (untaken.h), alone and as rows of the eval's
// pose variants (variants.h).
#include <catch2/catch.hpp>

#include <cmath>

#include "app/depthcap/eval/untaken.h"
#include "app/depthcap/eval/variants.h"
#include "tests/support/posed_person.h"

using namespace depthcap;
using namespace depthcap::app;

namespace {

Skeleton At(float x, float y, float z, float confidence = 1.0f) {
  Skeleton s;
  for (JointState& j : s.joints) j.position = {x, y, z}, j.confidence = confidence;
  return s;
}

// A streamed frame whose candidates are `top` and `near` (no live skeleton, no view).
StreamedFrame FrameOf(const std::vector<Skeleton>& top, const std::vector<Skeleton>& near) {
  static EvalFrame frame;  // no live skeleton, an empty view
  StreamedFrame f;
  f.frame = &frame;
  f.top = top, f.near = near;
  f.top_live.assign(top.size(), Skeleton{}), f.near_live.assign(near.size(), Skeleton{});
  f.near_dist.assign(near.size(), 0);
  return f;
}

}  // namespace

TEST_CASE("a robust average keeps the candidates nearest the median, per joint", "[eval][untaken]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  // Four candidates, torsos at x 0, 40, 80, 120; the left hand 100 mm right of the
  // torso in three of them, 900 mm in the fourth (a stray arm).
  std::vector<Skeleton> c;
  for (int i = 0; i < 4; ++i) {
    Skeleton s = At(40.0f * static_cast<float>(i), 0, 2000);
    s[Joint::kLeftHand].position.x += i == 3 ? 900.0f : 100.0f;
    c.push_back(s);
  }
  const Skeleton mean = AverageSkeletons(c, std::vector<float>(4, 1.0f), k);
  const Skeleton all = RobustAverageSkeletons(c, 1.0f, k);  // keep all: the plain mean
  for (size_t j = 0; j < kJointCount; ++j) {
    CHECK(all.joints[j].position.x == Approx(mean.joints[j].position.x));
    CHECK(all.joints[j].position.z == Approx(mean.joints[j].position.z));
  }
  CHECK(mean[Joint::kLeftHand].position.x == Approx(60 + 300));
  const Skeleton robust = RobustAverageSkeletons(c, 0.75f, k);     // 3 of 4 kept
  CHECK(robust[Joint::kTorso].position.x == Approx(60));           // the mean torso
  CHECK(robust[Joint::kLeftHand].position.x == Approx(60 + 100));  // the stray arm dropped
  CHECK(robust[Joint::kHead].position.x == Approx(60));
  CHECK(robust[Joint::kLeftHand].pixel.u == Approx(Project(k, robust[Joint::kLeftHand].position).u));
  CHECK(RobustAverageSkeletons(c, 0.0f, k)[Joint::kLeftHand].position.x == Approx(160));  // one kept
  CHECK(RobustAverageSkeletons({}, 0.5f, k).joints[3].confidence == 0);
  // As a variant: the same pool averaged robustly.
  const StreamedFrame f = FrameOf(c, {});
  PoseVariant v;
  v.top_k = 4;
  v.keep = 0.75f;
  CHECK(VariantPose(f, v, {})[Joint::kLeftHand].position.x == Approx(160));
  v.keep = 1.0f;  // the plain mean, as RefinePose makes it
  CHECK(VariantPose(f, v, {})[Joint::kLeftHand].position.x == Approx(360));
}

TEST_CASE("an unsure pool (large spread) is averaged wider", "[eval][untaken]") {
  // Two top motions whose left hands disagree by 400 mm, two nearest frames that agree.
  Skeleton a = At(0, 0, 2000), b = At(0, 0, 2000);
  a[Joint::kLeftHand].position.x = 200;
  b[Joint::kLeftHand].position.x = -200;
  const std::vector<Skeleton> top{a, b}, near{At(0, 0, 2000), At(0, 0, 2000)};
  // Each hand 200 mm off the mean; the other 13 non-torso joints 0: 200 / 14.
  CHECK(PoseSpread(top) == Approx(200.0 / 14));
  CHECK(PoseSpread(near) == Approx(0));
  CHECK(PoseSpread({a}) == 0);
  // Root-relative: the same pose shifted is no spread.
  CHECK(PoseSpread({At(0, 0, 2000), At(500, 0, 2000)}) == Approx(0));
  // The widened pool is the top-8 motions and 32 nearest frames: here all four.
  const StreamedFrame f = FrameOf(top, near);
  PoseVariant v;
  v.top_k = 1;
  v.widen = 10;  // a pool of one never widens (spread 0)
  CHECK(VariantPose(f, v, {})[Joint::kLeftHand].position.x == Approx(200));
  v.top_k = 2;  // spread 14.3 > 10: the four are averaged
  CHECK(VariantPose(f, v, {})[Joint::kLeftHand].position.x == Approx(0));
  v.top_k = 1;
  v.near_k = 1;  // {a, flat}: spread 100 / 14 = 7.1 <= 10: not widened
  CHECK(VariantPose(f, v, {})[Joint::kLeftHand].position.x == Approx(100));
  v.widen = 5;  // 7.1 > 5: widened
  CHECK(VariantPose(f, v, {})[Joint::kLeftHand].position.x == Approx(0));
}

TEST_CASE("a calibration scales and shifts the joints about the torso", "[eval][untaken]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton s = At(100, 0, 2000);
  s[Joint::kLeftHand].position = {400, -100, 2100};  // (300, -100, 100) from the torso
  PoseCalibration c;
  CHECK(CalibrateRootRelative(s, c, k)[Joint::kLeftHand].position.x == Approx(400));  // identity
  c.scale[static_cast<size_t>(Joint::kLeftHand)] = 1.5f;
  c.offset[static_cast<size_t>(Joint::kLeftHand)] = {-20, 10, 0};
  c.scale[static_cast<size_t>(Joint::kTorso)] = 3.0f;  // the torso is never moved
  c.offset[static_cast<size_t>(Joint::kTorso)] = {99, 99, 99};
  const Skeleton out = CalibrateRootRelative(s, c, k);
  CHECK(out[Joint::kLeftHand].position.x == Approx(100 + 450 - 20));
  CHECK(out[Joint::kLeftHand].position.y == Approx(-150 + 10));
  CHECK(out[Joint::kLeftHand].position.z == Approx(2000 + 150));
  CHECK(out[Joint::kLeftHand].pixel.u == Approx(Project(k, out[Joint::kLeftHand].position).u));
  CHECK(out[Joint::kTorso].position.x == Approx(100));
  CHECK(out[Joint::kHead].position.x == Approx(100));
  PoseVariant v;
  v.calibration = c;
  CHECK(VariantPose(FrameOf({s}, {}), v, {})[Joint::kLeftHand].position.x == Approx(530));
}

TEST_CASE("the differential live skeleton adds the live skeleton's difference from the candidates'",
          "[eval][untaken]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  Skeleton average = At(0, 0, 2500), live = At(50, 0, 2500), candidates = At(0, 0, 2500);
  average[Joint::kLeftHand].position = {300, 100, 2500};   // averaged output: hand 300 mm out
  candidates[Joint::kLeftHand].position = {400, 0, 2500};  // the candidates' morphological hands: 400 out
  live[Joint::kLeftHand].position = {50 + 460, 30, 2440};  // the live one: 460 out, 30 up, 60 nearer
  live[Joint::kHead].confidence = 0;                       // not found live
  const Skeleton d = DifferentialLive(average, live, candidates, k);
  // torso: average's plus the live torso's offset from the candidates' (50 mm in x).
  CHECK(d[Joint::kTorso].position.x == Approx(50));
  // hand: torso + the average's offset + (live offset - candidates' offset) = 50 + 300 + 60.
  CHECK(d[Joint::kLeftHand].position.x == Approx(410));
  CHECK(d[Joint::kLeftHand].position.y == Approx(130));
  CHECK(d[Joint::kLeftHand].position.z == Approx(2440));
  CHECK(d[Joint::kLeftHand].pixel.u == Approx(Project(k, d[Joint::kLeftHand].position).u));
  // a joint the live skeleton lacks keeps no confidence; the others keep the live one's.
  CHECK(d[Joint::kHead].confidence == 0);
  CHECK(d[Joint::kLeftHand].confidence == 1);
  // the same skeletons everywhere: the average itself.
  const Skeleton same = DifferentialLive(average, candidates, candidates, k);
  for (size_t j = 0; j < kJointCount; ++j) CHECK(same.joints[j].position.x == Approx(average.joints[j].position.x));
}

TEST_CASE("per part, each limb follows the candidates whose that limb agrees", "[eval][untaken]") {
  using namespace depthcap::testing;
  CHECK(PartOf(Joint::kLeftShoulder) == BodyPart::kTrunk);
  CHECK(PartOf(Joint::kLeftElbow) == BodyPart::kLeftArm);
  CHECK(PartOf(Joint::kRightHand) == BodyPart::kRightArm);
  CHECK(PartOf(Joint::kLeftHip) == BodyPart::kTrunk);
  CHECK(PartOf(Joint::kRightFoot) == BodyPart::kRightLeg);
  // The camera sees the left arm raised and the right one hanging. One candidate
  // raises both arms, the other neither: each is right about one arm.
  const PersonView view = ViewOf(LeftArmRaised());
  Skeleton both = LeftArmRaised();
  SetJoint(&both, Joint::kRightElbow, 200, 480), SetJoint(&both, Joint::kRightHand, 210, 740);
  const std::vector<Skeleton> pool{both, Standing()};
  std::vector<PartCosts> costs;
  for (const Skeleton& s : pool) {
    const SilhouetteFit fit = FitSilhouette(s, view, kPersonK);
    costs.push_back(PartSilhouetteCosts(s, fit, view, kPersonK, {}));
    CHECK(costs.back()[static_cast<size_t>(BodyPart::kTrunk)] >= fit.cover);  // the cover term in every part
  }
  const size_t left_arm = static_cast<size_t>(BodyPart::kLeftArm), right_arm = static_cast<size_t>(BodyPart::kRightArm);
  CHECK(costs[0][left_arm] < costs[1][left_arm]);
  CHECK(costs[1][right_arm] < costs[0][right_arm]);
  const std::vector<JointWeights> w = PartSilhouetteWeights(costs, 25.0f);
  REQUIRE(w.size() == 2);
  const size_t left = static_cast<size_t>(Joint::kLeftHand), right = static_cast<size_t>(Joint::kRightHand);
  CHECK(w[0][left] == Approx(1.0f));
  CHECK(w[1][left] < 0.5f);
  CHECK(w[1][right] == Approx(1.0f));
  CHECK(w[0][right] < 0.5f);
  const Skeleton out = AverageSkeletonsPerJoint(pool, w, kPersonK);
  CHECK(out[Joint::kLeftHand].position.y > 400.0f);   // mostly raised
  CHECK(out[Joint::kRightHand].position.y < 100.0f);  // mostly hanging
  for (const JointWeights& c : PartSilhouetteWeights(costs, 0.0f)) {
    for (float x : c) CHECK(x == 1.0f);
  }
  for (float c : PartSilhouetteCosts(both, FitSilhouette(both, view, kPersonK), PersonView{}, kPersonK, {}))
    CHECK(c == 0.0f);
  PoseRecipe r;  // RefinePose: one weight per candidate, both hands alike
  r.top_motions = 2;
  r.silhouette = SilhouetteWeighting{25.0f, {}};
  const Skeleton whole = RefinePose(pool, {}, nullptr, r, kPersonK, nullptr, {&view});
  CHECK(std::fabs((whole[Joint::kLeftHand].position.y - 740.0f) - (whole[Joint::kRightHand].position.y - 740.0f)) <
        1.0f);

  // As a variant: the same, with the fits computed from the frame's view or beforehand.
  EvalFrame frame;
  frame.view = view;
  StreamedSequence seq;
  seq.frames.push_back(FrameOf(pool, {}));
  seq.frames[0].frame = &frame;
  PoseVariant v;
  v.top_k = 2, v.silhouette = 25.0f, v.per_part = true;
  const Skeleton from_view = UnfusedPose(seq.frames[0], v);
  CHECK(from_view[Joint::kLeftHand].position.y == Approx(out[Joint::kLeftHand].position.y));
  CHECK(from_view[Joint::kRightHand].position.y == Approx(out[Joint::kRightHand].position.y));
  std::vector<StreamedSequence> streams{seq};
  AddSilhouetteFits(&streams, v.silhouette_params);
  REQUIRE(streams[0].frames[0].top_fit.size() == 2);
  const Skeleton fitted = UnfusedPose(streams[0].frames[0], v);
  CHECK(fitted[Joint::kLeftHand].position.y == from_view[Joint::kLeftHand].position.y);
  CHECK(fitted[Joint::kRightHand].position.y == from_view[Joint::kRightHand].position.y);
  v.per_part = false;  // the whole candidates' weights: both hands alike
  const Skeleton plain = UnfusedPose(seq.frames[0], v);
  CHECK(std::fabs((plain[Joint::kLeftHand].position.y - 740.0f) - (plain[Joint::kRightHand].position.y - 740.0f)) <
        1.0f);
}
