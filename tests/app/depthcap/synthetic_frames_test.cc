// train-pose --synthetic's frames: the built-in motions, and every Nth frame a random
// pose of the same body in the same room.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "app/depthcap/synthetic_frames.h"

using namespace depthcap;
using namespace depthcap::app;

namespace {

std::vector<Skeleton> Truths(int random_pose_every) {
  SyntheticTrainingOptions o;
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
