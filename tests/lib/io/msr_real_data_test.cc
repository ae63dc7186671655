// The readers on the real recordings in ../shared/data (skipped where absent).
#include <catch2/catch.hpp>

#include <algorithm>

#include "lib/io/msr_action3d.h"
#include "lib/io/raw_u16.h"
#include "lib/io/recording.h"
#include "tests/support/shared_data.h"

using namespace depthcap;
using depthcap::testing::SharedDataOrSkip;

TEST_CASE("Real MSR sequence: depth in mm agrees with its skeleton", "[io][data]") {
  const std::string dir = SharedDataOrSkip("msr-action3d");
  Result<std::vector<MsrSequence>> list = ListMsrSequences(dir);
  REQUIRE(list.ok());
  CHECK(list->size() > 400);
  const MsrSequence& seq = (*list)[0];
  Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
  REQUIRE(depth.ok());
  Result<std::vector<MsrSkeleton>> skel = ReadMsrSkeletons(seq.skeleton_path);
  REQUIRE(skel.ok());
  REQUIRE(depth->frames.size() == skel->size());

  // The torso's skeleton depth lies within 15 cm of the body's median depth, and most
  // projected joints land on the body: this checks the depth scale and the projection.
  size_t on_body = 0, joints = 0;
  for (size_t t = 0; t < depth->frames.size(); t += 5) {
    const DepthFrame& f = depth->frames[t];
    const Skeleton s = MsrToSkeleton((*skel)[t], f.intrinsics);
    std::vector<uint16_t> body;
    for (uint16_t d : f.depth_mm)
      if (d) body.push_back(d);
    REQUIRE(body.size() > 1000);
    std::nth_element(body.begin(), body.begin() + static_cast<long>(body.size() / 2), body.end());
    CHECK(std::abs(body[body.size() / 2] - s[Joint::kTorso].position.z) < 150.0f);
    // The joint order: head above neck above torso above the hips, the knees above
    // the feet; the person's right hand at larger X than the left shoulder.
    CHECK(s[Joint::kHead].position.y > s[Joint::kNeck].position.y);
    CHECK(s[Joint::kNeck].position.y > s[Joint::kTorso].position.y);
    CHECK(s[Joint::kTorso].position.y > s[Joint::kLeftHip].position.y);
    CHECK(s[Joint::kRightKnee].position.y > s[Joint::kRightFoot].position.y);
    CHECK(s[Joint::kRightShoulder].position.x > s[Joint::kLeftShoulder].position.x);
    for (const JointState& j : s.joints) {
      const int u = static_cast<int>(j.pixel.u + 0.5f), v = static_cast<int>(j.pixel.v + 0.5f);
      ++joints;
      if (u >= 0 && v >= 0 && u < f.width && v < f.height && f.at(u, v) != 0) ++on_body;
    }
  }
  CHECK(static_cast<double>(on_body) / static_cast<double>(joints) > 0.75);
}

TEST_CASE("Real raw Kinect frames read at 640x480", "[io][data]") {
  const std::string dir = SharedDataOrSkip("kinect-raw-640x480");
  Result<DepthSequence> seq = ReadRecording(dir);
  REQUIRE(seq.ok());
  CHECK(seq->frames.size() == 12);
  for (const DepthFrame& f : seq->frames) {
    CHECK(f.width == 640);
    const size_t nonzero =
        static_cast<size_t>(std::count_if(f.depth_mm.begin(), f.depth_mm.end(), [](uint16_t d) { return d > 0; }));
    CHECK(nonzero > 10000);
    CHECK(*std::max_element(f.depth_mm.begin(), f.depth_mm.end()) < 8000);
  }
}
