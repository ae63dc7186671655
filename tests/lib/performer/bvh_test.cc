#include <catch2/catch.hpp>

#include <string>

#include "lib/performer/bvh.h"
#include "lib/performer/bvh_motion.h"

namespace depthcap {
namespace {

std::string Chain(const std::string& rotation_channels, const std::string& frames) {
  return "HIERARCHY\nROOT A\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition " + rotation_channels +
         "\n  JOINT B\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 " + rotation_channels +
         "\n    End Site\n    {\n      OFFSET 0 10 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: .0083333\n" +
         frames;
}

void CheckNear(Vec3 got, Vec3 want) {
  CHECK(got.x == Approx(want.x).margin(1e-9));
  CHECK(got.y == Approx(want.y).margin(1e-9));
  CHECK(got.z == Approx(want.z).margin(1e-9));
}

TEST_CASE("a two-joint chain with known rotations lands where expected", "[performer][bvh]") {
  const Result<BvhClip> clip =
      ParseBvh(Chain("Zrotation Xrotation Yrotation", "1 2 3 90 0 0 0 0 0\n0 0 0 90 90 0 0 0 0\n"), "chain.bvh");
  REQUIRE(clip.ok());
  REQUIRE(clip->joints.size() == 2);
  CHECK(clip->channel_count == 9);
  CHECK(clip->frame_count == 2);
  CHECK(clip->frame_time_s == Approx(0.0083333));
  const BvhFramePositions f0 = BvhPositions(*clip, 0);
  CheckNear(f0.joints[0], {1, 2, 3});
  CheckNear(f0.joints[1], {-9, 2, 3});  // Rz(90) turns +Y into -X
  CheckNear(f0.end_sites[1], {-19, 2, 3});
  // Rz(90) * Rx(90): Rx first turns +Y into +Z, which Rz leaves alone.
  const BvhFramePositions f1 = BvhPositions(*clip, 1);
  CheckNear(f1.joints[1], {0, 0, 10});
}

TEST_CASE("rotations apply in the order the channels list them", "[performer][bvh]") {
  const Result<BvhClip> clip =
      ParseBvh(Chain("Xrotation Zrotation Yrotation", "0 0 0 90 90 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"), "order.bvh");
  REQUIRE(clip.ok());
  // Rx(90) * Rz(90): Rz first turns +Y into -X, which Rx leaves alone.
  CheckNear(BvhPositions(*clip, 0).joints[1], {-10, 0, 0});
  CheckNear(BvhRestPositions(*clip).end_sites[1], {0, 20, 0});
}

void CheckCorrupt(const std::string& text, const std::string& expected_fragment) {
  const Result<BvhClip> clip = ParseBvh(text, "bad.bvh");
  INFO(text);
  REQUIRE_FALSE(clip.ok());
  CHECK(clip.status().code() == StatusCode::kCorruption);
  INFO(clip.status().message());
  CHECK(clip.status().message().rfind("bad.bvh:", 0) == 0);
  CHECK(clip.status().message().find(expected_fragment) != std::string::npos);
}

TEST_CASE("bad BVH text gives errors naming the file and line", "[performer][bvh]") {
  const std::string good = Chain("Zrotation Xrotation Yrotation", "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n");
  REQUIRE(ParseBvh(good, "good.bvh").ok());
  CheckCorrupt("", "expected 'HIERARCHY'");
  CheckCorrupt(good.substr(0, good.find("MOTION")), "expected 'MOTION'");
  CheckCorrupt(good.substr(0, 60), "bad.bvh:");
  std::string no_brace = good;
  no_brace.replace(no_brace.find("  JOINT B\n  {"), 13, "  JOINT B\n");
  CheckCorrupt(no_brace, ":8: expected '{'");
  CheckCorrupt(Chain("Zrotation Xrotation Wrotation", "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"), "channel names");
  CheckCorrupt(Chain("Zrotation Xrotation Yrotation", "0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"),
               ":19: frame 0 has 8 values, expected 9");
  CheckCorrupt(Chain("Zrotation Xrotation Yrotation", "0 0 0 0 zero 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"),
               ":19: expected a number");
  CheckCorrupt(Chain("Zrotation Xrotation Yrotation", "0 0 0 0 0 0 0 0 0\n"), "declares 2 frames but has 1");
  CheckCorrupt(Chain("Zrotation Xrotation Yrotation", "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n1 1 1 1 1 1 1 1 1\n"),
               "more frames");
  std::string big_count = good;
  big_count.replace(big_count.find("CHANNELS 3"), 10, "CHANNELS 9");
  CheckCorrupt(big_count, "channel count");
}

TEST_CASE("a BVH without the joints we need is refused by name", "[performer][bvh]") {
  const Result<BvhClip> clip =
      ParseBvh(Chain("Zrotation Xrotation Yrotation", "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"), "chain.bvh");
  REQUIRE(clip.ok());
  const Result<MotionClip> m = MotionFromBvh(*clip, {});
  REQUIRE_FALSE(m.ok());
  CHECK(m.status().message().find("chain.bvh") != std::string::npos);
  CHECK(m.status().message().find("head") != std::string::npos);
}

}  // namespace
}  // namespace depthcap
