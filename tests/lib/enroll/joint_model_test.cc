// Enrollment with a database's joint model (lib/forest): the live skeleton each
// frame stores is the estimator's, as the daemon's live skeleton is then, and
// --skeleton estimated stores it as the pose.
#include <catch2/catch.hpp>

#include <optional>
#include <vector>

#include "lib/enroll/enroll.h"
#include "lib/enroll/performer_source.h"
#include "lib/forest/estimate.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "tests/support/joint_model.h"

using namespace depthcap;

namespace {

SyntheticRecording Squat(size_t frames) {
  SyntheticRecording r;
  r.motion = "squat";
  r.frames = frames;
  r.placement.z_mm = 3000;
  r.seed = 7;
  return r;
}

std::vector<DepthFrame> Frames(const SyntheticRecording& r) {
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  std::vector<DepthFrame> out;
  DepthFrame frame;
  std::optional<Skeleton> truth;
  for (size_t guard = 0; guard < 100 && *(*source)->Next(&frame, &truth); ++guard) out.push_back(frame);
  return out;
}

bool SamePositions(const Skeleton& a, const Skeleton& b) {
  for (size_t j = 0; j < kJointCount; ++j) {
    if (!(a.joints[j].position.x == b.joints[j].position.x && a.joints[j].position.y == b.joints[j].position.y &&
          a.joints[j].position.z == b.joints[j].position.z))
      return false;
  }
  return true;
}

TEST_CASE("with a joint model, each frame's live skeleton is the estimator's", "[enroll][joint_model]") {
  const SyntheticRecording r = Squat(8);
  const forest::Forest& model = testing::SmallJointModel();
  EnrollOptions options;
  options.joint_model = &model;
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), options);
  REQUIRE(m.ok());
  REQUIRE(m->frames.size() >= 6);
  const std::vector<DepthFrame> frames = Frames(r);
  size_t unlike_morph = 0;
  for (const MotionFrame& f : m->frames) {
    INFO("frame " << f.frame_index);
    REQUIRE(f.has_live);
    const Result<Segmentation> seg = SegmentPerson(frames[f.frame_index]);
    REQUIRE(seg.ok());
    const Result<Skeleton> want = forest::EstimateSkeleton(model, frames[f.frame_index], seg->mask);
    REQUIRE(want.ok());
    CHECK(SamePositions(f.live, *want));
    const Result<Skeleton> morph = MorphologicalSkeleton(frames[f.frame_index], seg->mask);
    unlike_morph += !morph.ok() || !SamePositions(f.live, *morph);
  }
  CHECK(unlike_morph == m->frames.size());
  // The pose stays the ground truth (the default source).
  CHECK_FALSE(SamePositions(m->frames[0].skeleton, m->frames[0].live));
}

TEST_CASE("enrolling with the estimated skeleton stores it as the pose, and needs a model", "[enroll][joint_model]") {
  const SyntheticRecording r = Squat(5);
  EnrollOptions options;
  options.skeleton = SkeletonSource::kEstimated;
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  Result<Motion> refused = EnrollMotion(**source, SyntheticLabel(r), options);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.status().code() == StatusCode::kInvalidArgument);
  CHECK_THAT(refused.status().message(), Catch::Contains("needs a database with a joint model"));
  options.joint_model = &testing::SmallJointModel();
  auto again = OpenSyntheticSource(r);
  REQUIRE(again.ok());
  Result<Motion> m = EnrollMotion(**again, SyntheticLabel(r), options);
  REQUIRE(m.ok());
  REQUIRE_FALSE(m->frames.empty());
  for (const MotionFrame& f : m->frames) CHECK(SamePositions(f.skeleton, f.live));
}

}  // namespace
