// train-pose --synthetic's frames: the built-in motions, and every Nth frame a random
// pose of the same body in the same room; extra motions (BVH clips) after them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "app/depthcap/synthetic_frames.h"
#include "lib/performer/motion.h"

using namespace depthcap;
using namespace depthcap::app;

namespace {

std::vector<Skeleton> Truths(int random_pose_every, std::vector<MotionClip> extra = {}) {
  SyntheticTrainingOptions o;
  o.extra_motions = std::move(extra);
  o.heights_mm = {1750};
  o.phases = 2;
  o.random_pose_every = random_pose_every;
  std::vector<Skeleton> out;
  ForEachSyntheticTrainingFrame(o,
                                [&](const DepthFrame&, const Mask&, const Skeleton& truth) { out.push_back(truth); });
  return out;
}

float Bone(const Skeleton& s, Joint a, Joint b) {
  const Point3 p = s[a].position, q = s[b].position;
  return std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}

float Moved(const Skeleton& a, const Skeleton& b, Joint j) {
  const Point3 p = a[j].position, q = b[j].position;
  return std::fabs(p.x - q.x) + std::fabs(p.y - q.y) + std::fabs(p.z - q.z);
}

// The largest change, mm, of the distance between any two joints: 0 for the same pose
// anywhere and facing anywhere.
float LargestDistanceChange(const Skeleton& a, const Skeleton& b) {
  float worst = 0;
  for (size_t i = 0; i < kJointCount; ++i)
    for (size_t j = i + 1; j < kJointCount; ++j) {
      const auto ji = static_cast<Joint>(i), jj = static_cast<Joint>(j);
      worst = std::max(worst, std::fabs(Bone(a, ji, jj) - Bone(b, ji, jj)));
    }
  return worst;
}

}  // namespace

TEST_CASE("every second synthetic training frame is a random pose of the same body", "[app][train-pose]") {
  const std::vector<Skeleton> motions = Truths(0), mixed = Truths(2), again = Truths(2);
  REQUIRE(motions.size() == 18);  // 9 motions, 1 height, 2 phases; the performer always found
  REQUIRE(mixed.size() == motions.size());
  size_t random = 0;
  for (size_t i = 0; i < mixed.size(); ++i) {
    INFO("frame " << i);
    for (size_t j = 0; j < kJointCount; ++j) CHECK(mixed[i].joints[j].position.x == again[i].joints[j].position.x);
    const bool odd_phase = i % 2 == 1;
    const float hands_moved =
        Moved(mixed[i], motions[i], Joint::kLeftHand) + Moved(mixed[i], motions[i], Joint::kRightHand);
    if (!odd_phase) {
      CHECK(hands_moved == 0);  // the motion's own frame, in the same place and room
      continue;
    }
    random += hands_moved > 50;
    for (auto [a, b] : {std::pair{Joint::kLeftElbow, Joint::kLeftHand}, std::pair{Joint::kRightKnee, Joint::kRightFoot},
                        std::pair{Joint::kRightShoulder, Joint::kRightElbow}}) {
      CHECK(Bone(mixed[i], a, b) == Approx(Bone(motions[i], a, b)).margin(0.5));
    }
  }
  CHECK(random == mixed.size() / 2);
}

TEST_CASE("extra motions are rendered after the built-in ones, which stay the same", "[app][train-pose]") {
  const std::vector<Skeleton> built_in = Truths(2);
  Result<MotionClip> squat = ProceduralMotion("squat");
  REQUIRE(squat.ok());
  // A sampled clip, as MotionFromBvh makes one: the squat's poses at 50 fps.
  MotionClip sampled;
  sampled.name = "sampled squat";
  sampled.body = squat->body;
  sampled.native_height_mm = squat->body.height_mm;
  sampled.frame_time_s = 0.02;
  for (int k = 0; k * sampled.frame_time_s < squat->duration_s; ++k)
    sampled.frames.push_back(SampleMotion(*squat, k * sampled.frame_time_s));
  sampled.duration_s = sampled.frame_time_s * static_cast<double>(sampled.frames.size());
  const std::vector<Skeleton> with_extra = Truths(2, {sampled});
  REQUIRE(with_extra.size() == built_in.size() + 2);  // 1 more motion, 1 height, 2 phases
  for (size_t i = 0; i < built_in.size(); ++i) {
    INFO("frame " << i);
    for (size_t j = 0; j < kJointCount; ++j)
      CHECK(with_extra[i].joints[j].position.y == built_in[i].joints[j].position.y);
  }
  // Its first phase is the clip's pose, the built-in squat's first phase, elsewhere
  // in another room: the same distances between every two joints, and not the first
  // motion's.
  const std::vector<std::string>& names = MotionNames();
  const size_t squat_at = 2 * static_cast<size_t>(std::find(names.begin(), names.end(), "squat") - names.begin());
  REQUIRE(squat_at > 0);
  REQUIRE(squat_at < built_in.size());
  const Skeleton& first = with_extra[built_in.size()];
  CHECK(LargestDistanceChange(first, built_in[squat_at]) < 5);
  CHECK(LargestDistanceChange(first, built_in[0]) > 100);
}
