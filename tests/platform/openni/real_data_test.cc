// One real MSR Action3D .mat played through the driver and recorded: the frames that
// come out are the frames lib/io reads.
#include <catch2/catch.hpp>

#include "lib/io/msr_action3d.h"
#include "platform/openni/frame_source.h"
#include "platform/openni/recorder.h"
#include "tests/platform/openni/test_recordings.h"
#include "tests/support/mat_writer.h"
#include "tests/support/shared_data.h"

namespace depthcap {
namespace {

TEST_CASE("a real MSR sequence through the virtual camera and an .oni is pixel-identical to lib/io") {
  const std::string mat = testing::SharedDataOrSkip("msr-action3d/depth/a01_s01_e01_sdepth.mat");
  Result<DepthSequence> truth = ReadMsrDepth(mat);
  REQUIRE(truth.ok());
  RecordRequest request;
  request.uri = "depthcap-virtual://msr?file=" + mat + "&loop=0";
  request.output_path = testing::MakeTempDir() + "/msr.oni";
  request.frames = 8;
  Result<RecordReport> report = RecordOni(request);
  INFO(report.status().ToString());
  REQUIRE(report.ok());
  CHECK(report->fps == 15);
  CHECK(report->width == 320);
  CHECK(report->frames_in_file >= report->frames_delivered);  // the listener may lag (recorder.cc)

  auto player = OpenNiFrameSource::Open(request.output_path);
  REQUIRE(player.ok());
  // OpenNI2's Recorder takes frames only once its own thread has handled the start
  // (OniRecorder.cpp: record() refuses them before), so under a slow emulator the
  // file may begin a frame or two into the sequence; the file's numbers are its own
  // (1..n). From the sequence frame the file begins with, every frame follows in order.
  size_t first = 0;
  for (int i = 0; i < report->frames_in_file; ++i) {
    Result<DepthFrame> f = (*player)->Next();
    REQUIRE(f.ok());
    REQUIRE(f->frame_number == static_cast<uint64_t>(i + 1));
    if (i == 0) {
      while (first < 3 && f->depth_mm != truth->frames[first].depth_mm) ++first;
      INFO("the file's first frame is none of the sequence's first 3");
      REQUIRE(first < 3);
    }
    REQUIRE(first + static_cast<size_t>(i) < truth->frames.size());
    CHECK(f->depth_mm == truth->frames[first + static_cast<size_t>(i)].depth_mm);
    CHECK(f->intrinsics.fx == Approx(285.0).epsilon(0.001));
  }
}

}  // namespace
}  // namespace depthcap
