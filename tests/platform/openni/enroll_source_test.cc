// Enrollment from OpenNI2: the virtual camera recorded into a real .oni, then that
// file (and the live camera) enrolled with the morphological skeleton.
#include <catch2/catch.hpp>

#include <filesystem>

#include "platform/openni/enroll_source.h"
#include "platform/openni/recorder.h"
#include "tests/platform/openni/test_recordings.h"
#include "tests/support/mat_writer.h"

namespace depthcap {

TEST_CASE("an .oni recording of the synthetic performer enrolls frame by frame") {
  const std::string oni = testing::MakeTempDir() + "/punch.oni";
  RecordRequest request;
  request.uri = "depthcap-virtual://synthetic?motion=punch&seed=2";
  request.output_path = oni;
  request.frames = 12;
  Result<RecordReport> report = RecordOni(request);
  REQUIRE(report.ok());

  auto source = OpenOpenNiEnrollmentSource(oni, 0);
  REQUIRE(source.ok());
  CHECK((*source)->frame_count() == static_cast<size_t>(report->frames_in_file));
  EnrollOptions options;
  options.skeleton = SkeletonSource::kMorphological;
  EnrollStats stats;
  MotionLabel label;
  label.name = "punch-oni";
  Result<Motion> motion = EnrollMotion(**source, label, options, &stats);
  REQUIRE(motion.ok());
  CHECK(stats.frames_read == static_cast<size_t>(report->frames_in_file));
  CHECK(motion->frames.size() + stats.no_person + stats.no_outline == stats.frames_read);
  CHECK(motion->frames.size() * 2 >= stats.frames_read);  // the person is found in most frames
  for (const MotionFrame& f : motion->frames) {
    CHECK(f.skeleton[Joint::kHead].confidence > 0);
    CHECK(f.skeleton[Joint::kHead].position.y > f.skeleton[Joint::kTorso].position.y);
  }
  source->reset();  // one player of the file at a time
  // Ground truth cannot come from an OpenNI2 source.
  auto again = OpenOpenNiEnrollmentSource(oni, 3);
  REQUIRE(again.ok());
  CHECK((*again)->frame_count() == 3);
  CHECK(EnrollMotion(**again, label, EnrollOptions{}).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("a live OpenNI2 source needs a frame count to enroll") {
  auto live = OpenOpenNiEnrollmentSource("depthcap-virtual://synthetic?motion=squat", 0);
  REQUIRE_FALSE(live.ok());
  CHECK(live.status().message().find("--frames") != std::string::npos);
  CHECK(OpenOpenNiEnrollmentSource("/nonexistent/x.oni", 0).status().code() == StatusCode::kNotFound);
}

}  // namespace depthcap
