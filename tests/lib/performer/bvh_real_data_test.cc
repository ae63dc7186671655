// The CMU motion capture files (../shared/data/cmu-mocap), skipped when absent.
#include <catch2/catch.hpp>

#include <algorithm>

#include "lib/io/file_bytes.h"
#include "lib/performer/bvh_motion.h"
#include "tests/support/shared_data.h"

namespace depthcap {
namespace {

// Subject 131's skeleton is 1.37 m from toe tips to the top of the head in both files
// (the CMU unit is 1/0.45 inch; the scaled file uses the same factor): a short person,
// so the plausible range here starts at 1.2 m.
TEST_CASE("CMU 131_01 and its metre-scaled copy read as the same person facing the camera", "[performer][bvh][data]") {
  const std::string dir = testing::SharedDataOrSkip("cmu-mocap");
  for (const char* name : {"131_01.bvh", "scaled_131_01.bvh"}) {
    INFO(name);
    const Result<BvhClip> clip = ReadBvhFile(dir + "/" + name);
    REQUIRE(clip.ok());
    CHECK(clip->joints.size() == 31);
    CHECK(clip->frame_count == (std::string(name) == "131_01.bvh" ? 994u : 995u));
    CHECK(clip->values.size() == clip->frame_count * clip->channel_count);
    CHECK(clip->frame_time_s == Approx(1.0 / 120).epsilon(0.01));
    const Result<MotionClip> m = MotionFromBvh(*clip, {});
    REQUIRE(m.ok());
    CHECK(m->frames.size() == clip->frame_count);
    CHECK(m->native_height_mm > 1200);
    CHECK(m->native_height_mm == Approx(1370).margin(20));
    CHECK(m->native_height_mm < 2000);
    // Standing at the start: head well above the feet, right hand at the person's right.
    const Pose p = SampleMotion(*m, 0);
    CHECK(p[Joint::kHead].y - std::min(p[Joint::kLeftFoot].y, p[Joint::kRightFoot].y) > 1300);
    CHECK(p[Joint::kRightHip].x > p[Joint::kLeftHip].x);
    CHECK(p[Joint::kRightShoulder].x > p[Joint::kLeftShoulder].x);
  }
}

TEST_CASE("the other CMU clips parse with their declared frame counts", "[performer][bvh][data]") {
  const std::string dir = testing::SharedDataOrSkip("cmu-mocap");
  for (const auto& [name, frames] : {std::pair{"131_02.bvh", 1247u}, std::pair{"131_03.bvh", 1102u}}) {
    const Result<BvhClip> clip = ReadBvhFile(dir + "/" + name);
    REQUIRE(clip.ok());
    CHECK(clip->frame_count == frames);
    CHECK(MotionFromBvh(*clip, {}).ok());
  }
}

TEST_CASE("a truncated copy of a CMU file is refused with the line", "[performer][bvh][data]") {
  const std::string dir = testing::SharedDataOrSkip("cmu-mocap");
  const Result<std::string> text = ReadFileText(dir + "/131_01.bvh");
  REQUIRE(text.ok());
  const Result<BvhClip> cut = ParseBvh(text->substr(0, text->size() / 2), "131_01-cut.bvh");
  REQUIRE_FALSE(cut.ok());
  CHECK(cut.status().message().rfind("131_01-cut.bvh:", 0) == 0);
  CHECK(cut.status().code() == StatusCode::kCorruption);
}

}  // namespace
}  // namespace depthcap
