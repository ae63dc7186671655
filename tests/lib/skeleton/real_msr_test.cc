// The morphological skeleton on real MSR Action3D frames against their ground truth.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "lib/io/msr_action3d.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "tests/support/shared_data.h"

using namespace depthcap;

namespace {

// MSR frames have no background: the body is every pixel with a reading.
Mask ReadingMask(const DepthFrame& frame) {
  Mask mask(frame.width, frame.height);
  for (size_t i = 0; i < frame.depth_mm.size(); ++i) mask.data[i] = frame.depth_mm[i] ? 1 : 0;
  return mask;
}

float Distance(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

struct Errors {
  double sum_mm = 0;
  double sum_centre_mm = 0;  // the same joints all put at our torso joint
  long joints = 0;
  long frames = 0;
  long failed = 0;
};

void Evaluate(const std::string& dir, const std::string& name, size_t frames, Errors* e) {
  Result<DepthSequence> depth = ReadMsrDepth(dir + "/depth/" + name + "_sdepth.mat");
  Result<std::vector<MsrSkeleton>> truth = ReadMsrSkeletons(dir + "/skeleton/" + name + "_skeleton3D.txt");
  REQUIRE(depth.ok());
  REQUIRE(truth.ok());
  const size_t n = std::min({frames, depth->frames.size(), truth->size()});
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame& frame = depth->frames[i];
    const Skeleton gt = MsrToSkeleton((*truth)[i], frame.intrinsics);
    ++e->frames;
    const Result<Skeleton> s = MorphologicalSkeleton(frame, ReadingMask(frame));
    if (!s.ok()) {
      ++e->failed;
      continue;
    }
    for (size_t j = 0; j < kJointCount; ++j) {
      if (gt.joints[j].confidence <= 0 || s->joints[j].confidence <= 0) continue;
      e->sum_mm += Distance(s->joints[j].position, gt.joints[j].position);
      e->sum_centre_mm += Distance((*s)[Joint::kTorso].position, gt.joints[j].position);
      ++e->joints;
    }
  }
}

}  // namespace

// 40 frames (the first 20 of a two-hand wave by s01 and of a side kick by s06).
// Measured: 105.8 mm over 600 joints, no failed frame; every joint put at our torso
// joint scores 504.8 mm on the same frames. The bounds leave about 40% margin.
TEST_CASE("real MSR frames: mean joint error is bounded", "[skeleton][real]") {
  const std::string dir = testing::SharedDataOrSkip("msr-action3d");
  Errors e;
  Evaluate(dir, "a11_s01_e01", 20, &e);
  Evaluate(dir, "a15_s06_e01", 20, &e);
  REQUIRE(e.frames == 40);
  CHECK(e.failed == 0);
  REQUIRE(e.joints > 0);
  const double mean_mm = e.sum_mm / static_cast<double>(e.joints);
  const double centre_mm = e.sum_centre_mm / static_cast<double>(e.joints);
  INFO("mean joint error " << mean_mm << " mm over " << e.joints << " joints; all at the torso: " << centre_mm);
  CHECK(mean_mm < 150.0);
  CHECK(mean_mm < 0.6 * centre_mm);
}
