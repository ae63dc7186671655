#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>
#include <vector>

#include "lib/performer/motion.h"
#include "lib/performer/vec3.h"
#include "tests/support/limbs.h"

namespace depthcap {
namespace {

// The rigid segments: the limbs, the neck, the shoulder and hip lines and the spine.
std::vector<std::pair<Joint, Joint>> Bones() {
  std::vector<std::pair<Joint, Joint>> bones(testing::kLimbs.begin(), testing::kLimbs.end());
  bones.insert(bones.end(), {{Joint::kNeck, Joint::kHead},
                             {Joint::kLeftShoulder, Joint::kRightShoulder},
                             {Joint::kLeftHip, Joint::kRightHip},
                             {Joint::kTorso, Joint::kNeck}});
  return bones;
}

double Bone(const Pose& p, std::pair<Joint, Joint> b) { return Length(ToVec3(p[b.first]) - ToVec3(p[b.second])); }

// Mean joint distance (mm) between two motions sampled at the same loop phase.
double MeanDistance(const MotionClip& a, const MotionClip& b) {
  double sum = 0;
  const int steps = 40;
  for (int i = 0; i < steps; ++i) {
    const Pose pa = SampleMotion(a, a.duration_s * i / steps), pb = SampleMotion(b, b.duration_s * i / steps);
    for (size_t j = 0; j < kJointCount; ++j) sum += Length(ToVec3(pa.joints[j]) - ToVec3(pb.joints[j]));
  }
  return sum / (steps * static_cast<double>(kJointCount));
}

TEST_CASE("there are at least 8 procedural motions and unknown names fail", "[performer][motion]") {
  CHECK(MotionNames().size() >= 8);
  for (const std::string& n : MotionNames()) CHECK(ProceduralMotion(n).ok());
  const Result<MotionClip> bad = ProceduralMotion("moonwalk");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().code() == StatusCode::kNotFound);
  CHECK(bad.status().message().find("moonwalk") != std::string::npos);
}

TEST_CASE("bone lengths stay constant over every motion", "[performer][motion]") {
  const std::vector<std::pair<Joint, Joint>> bones = Bones();
  for (const std::string& n : MotionNames()) {
    const MotionClip m = *ProceduralMotion(n);
    const Pose first = SampleMotion(m, 0);
    for (double t = 0; t < m.duration_s; t += 1.0 / 30) {
      const Pose p = SampleMotion(m, t);
      for (const auto& b : bones) CHECK(Bone(p, b) == Approx(Bone(first, b)).margin(0.05));
    }
  }
}

TEST_CASE("each of the motions differs from the others", "[performer][motion]") {
  std::vector<MotionClip> all;
  for (const std::string& n : MotionNames()) all.push_back(*ProceduralMotion(n));
  for (size_t i = 0; i < all.size(); ++i) {
    for (size_t j = i + 1; j < all.size(); ++j) {
      INFO(all[i].name << " vs " << all[j].name);
      CHECK(MeanDistance(all[i], all[j]) > 30.0);
    }
  }
}

TEST_CASE("motions loop smoothly and move", "[performer][motion]") {
  for (const std::string& n : MotionNames()) {
    const MotionClip m = *ProceduralMotion(n);
    INFO(n);
    const Pose start = SampleMotion(m, 0), end = SampleMotion(m, m.duration_s - 1e-6);
    const Pose wrapped = SampleMotion(m, m.duration_s + 0.25), inside = SampleMotion(m, 0.25);
    for (size_t j = 0; j < kJointCount; ++j) {
      CHECK(Length(ToVec3(start.joints[j]) - ToVec3(end.joints[j])) < 1.0);
      CHECK(Length(ToVec3(wrapped.joints[j]) - ToVec3(inside.joints[j])) < 1e-3);
    }
    double max_step = 0, max_motion = 0;
    Pose previous = start;
    for (double t = 1.0 / 30; t < m.duration_s; t += 1.0 / 30) {
      const Pose p = SampleMotion(m, t);
      for (size_t j = 0; j < kJointCount; ++j) {
        max_step = std::max(max_step, Length(ToVec3(p.joints[j]) - ToVec3(previous.joints[j])));
        max_motion = std::max(max_motion, Length(ToVec3(p.joints[j]) - ToVec3(start.joints[j])));
      }
      previous = p;
    }
    CHECK(max_step < 250.0);    // no jumps at 30 fps: under 7.5 m/s (a punch's fist)
    CHECK(max_motion > 100.0);  // something moves by more than 10 cm
  }
}

TEST_CASE("feet stay on or above the floor", "[performer][motion]") {
  for (const std::string& n : MotionNames()) {
    const MotionClip m = *ProceduralMotion(n);
    for (double t = 0; t < m.duration_s; t += 0.1) {
      const Pose p = SampleMotion(m, t);
      CHECK(std::min(p[Joint::kLeftFoot].y, p[Joint::kRightFoot].y) >= 60.0);
      CHECK(p[Joint::kHead].y > 900.0);
    }
  }
}

}  // namespace
}  // namespace depthcap
