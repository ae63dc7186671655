// Virtual camera -> openni::Recorder -> .oni -> Debian's OniFile player: every frame
// from the first recorded present, pixels identical to the source frames, stepped and
// real-time playback. OpenNI2's Recorder takes frames only once its own thread has
// handled the start (docs/virtual-camera.md), so the file may begin a frame into the
// camera's loop: the tests find where from its first frame.
#include <catch2/catch.hpp>

#include <filesystem>

#include "platform/openni/frame_source.h"
#include "platform/openni/recorder.h"
#include "tests/platform/openni/test_recordings.h"
#include "tests/support/mat_writer.h"

namespace depthcap {
namespace {

int CountMismatches(const DepthFrame& f, int i) {
  int mismatches = 0;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) mismatches += f.at(u, v) != testing::GeneratedDepth(i, u, v);
  }
  return mismatches;
}

// Which of the `pass` generated frames `f` is; -1 when none.
int PatternOf(const DepthFrame& f, int pass) {
  for (int i = 0; i < pass; ++i) {
    if (CountMismatches(f, i) == 0) return i;
  }
  return -1;
}

// Records `frames` frames of a looping generated folder of `pass` frames.
std::string Record(int pass, int frames, RecordReport* report) {
  const std::string dir = testing::WriteGeneratedFrames(pass);
  RecordRequest request;
  request.uri = testing::RawUri(dir, "&fps=30");
  request.output_path = dir + "/out.oni";
  request.frames = frames;
  Result<RecordReport> r = RecordOni(request);
  INFO(r.status().ToString());
  REQUIRE(r.ok());
  *report = *r;
  return request.output_path;
}

TEST_CASE("a recording of the virtual camera holds every delivered frame, pixel-exact, in stepped playback") {
  const int kPass = 4, kFrames = 10;
  RecordReport report;
  const std::string oni = Record(kPass, kFrames, &report);
  CHECK(report.frames_requested == kFrames);
  CHECK(report.frames_delivered >= kFrames);
  CHECK(report.frames_in_file >= report.frames_delivered);  // the listener may lag (recorder.cc)

  auto player = OpenNiFrameSource::Open(oni);
  REQUIRE(player.ok());
  CHECK((*player)->info().is_file);
  CHECK((*player)->info().frame_count == report.frames_in_file);
  CHECK((*player)->info().fps == 30);
  int read = 0, first = 0;
  for (; read < 2 * kFrames && !(*player)->finished(); ++read) {
    Result<DepthFrame> f = (*player)->Next();
    if (!f.ok() && (*player)->finished()) break;
    REQUIRE(f.ok());
    CHECK(f->frame_number == static_cast<uint64_t>(read + 1));
    if (read == 0) first = PatternOf(*f, kPass);
    REQUIRE(first >= 0);
    CHECK(CountMismatches(*f, (first + read) % kPass) == 0);  // the camera looped over 4 frames
    CHECK(f->intrinsics.fx == Approx(571.0).epsilon(0.01));
  }
  CHECK(read == report.frames_in_file);
}

// Was hidden while closing a real-time player crashed libOniFile (1 run in 16); the
// frame source now parks the player and joins its thread before the stream goes.
TEST_CASE("real-time playback of a recording delivers its frames in order and ends", "[realtime]") {
  RecordReport report;
  const std::string oni = Record(3, 6, &report);
  FrameSourceOptions options;
  options.playback = OniPlayback::kRealTime;
  auto player = OpenNiFrameSource::Open(oni, options);
  REQUIRE(player.ok());
  uint64_t last = 0;
  int read = 0, first = 0;  // the pattern of the file's frame 1
  for (; read < 20 && !(*player)->finished(); ++read) {
    Result<DepthFrame> f = (*player)->Next();
    REQUIRE(f.ok());
    CHECK(f->frame_number > last);
    last = f->frame_number;
    const int shift = static_cast<int>((f->frame_number - 1) % 3);
    if (read == 0) {
      const int pattern = PatternOf(*f, 3);
      REQUIRE(pattern >= 0);
      first = (pattern - shift + 3) % 3;
    }
    CHECK(CountMismatches(*f, (first + shift) % 3) == 0);
  }
  CHECK((*player)->finished());
  CHECK(last == static_cast<uint64_t>(report.frames_in_file));
}

TEST_CASE("record --seconds takes the stream's rate") {
  const std::string dir = testing::WriteGeneratedFrames(2);
  RecordRequest request;
  request.uri = testing::RawUri(dir, "&fps=20");
  request.output_path = dir + "/seconds.oni";
  request.seconds = 0.25;
  Result<RecordReport> r = RecordOni(request);
  REQUIRE(r.ok());
  CHECK(r->frames_requested == 5);
  CHECK(r->frames_in_file == r->frames_delivered);
}

}  // namespace
}  // namespace depthcap
