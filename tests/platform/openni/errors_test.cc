// Bad URIs and missing files give clear errors (and never crash).
#include <catch2/catch.hpp>

#include <filesystem>

#include "platform/openni/frame_source.h"
#include "platform/openni/recorder.h"
#include "tests/support/mat_writer.h"

namespace depthcap {
namespace {

std::string OpenError(const std::string& uri) {
  auto source = OpenNiFrameSource::Open(uri);
  REQUIRE_FALSE(source.ok());
  return source.status().ToString();
}

TEST_CASE("a missing .mat names the file") {
  const std::string text = OpenError("depthcap-virtual://msr?file=/nonexistent/a01_s01_e01_sdepth.mat");
  CHECK_THAT(text, Catch::Contains("/nonexistent/a01_s01_e01_sdepth.mat: no such file"));
}

TEST_CASE("an unknown kind, option or motion is named, with what is accepted") {
  CHECK_THAT(OpenError("depthcap-virtual://video?file=x"), Catch::Contains("unknown kind 'video'"));
  CHECK_THAT(OpenError("depthcap-virtual://raw?dir=/tmp&speed=2"), Catch::Contains("unknown option 'speed'"));
  CHECK_THAT(OpenError("depthcap-virtual://synthetic?motion=moonwalk"), Catch::Contains("high_wave"));
  CHECK_THAT(OpenError("depthcap-virtual://raw?dir=/nonexistent-folder"), Catch::Contains("no such folder"));
}

TEST_CASE("a folder without frames, a missing .oni and an unknown device URI fail cleanly") {
  const std::string empty = testing::MakeTempDir();
  CHECK_THAT(OpenError("depthcap-virtual://raw?dir=" + empty), Catch::Contains("holds no .u16 frame"));
  CHECK_THAT(OpenError(empty + "/missing.oni"), Catch::Contains("no such .oni file"));
  CHECK_THAT(OpenError("usb://nothing-here"), Catch::Contains("usb://nothing-here"));
}

TEST_CASE("a driver URI ending in .oni is the driver's to judge, not a missing .oni file") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = dir + "/take.oni";
  std::vector<double> values(240 * 320 * 3, 400.0);
  REQUIRE(testing::WriteMat(path, "depth", 240, 320, 3, values));  // exists, but is no .oni
  const std::string text = OpenError("depthcap-virtual://msr?file=" + path);
  CHECK_THAT(text, !Catch::Contains("no such .oni file"));
  CHECK_THAT(text, Catch::Contains(path));
}

TEST_CASE("a truncated .mat is reported as corrupt through OpenNI2") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = dir + "/a01_s01_e01_sdepth.mat";
  std::vector<double> values(240 * 320 * 3, 400.0);
  REQUIRE(testing::WriteMat(path, "depth", 240, 320, 3, values));
  std::filesystem::resize_file(path, 200);
  CHECK_THAT(OpenError("depthcap-virtual://msr?file=" + path), Catch::Contains(path));
}

TEST_CASE("recording from a bad URI fails before writing, and needs a length") {
  RecordRequest request;
  request.uri = "depthcap-virtual://msr?file=/nonexistent.mat";
  request.output_path = testing::MakeTempDir() + "/x.oni";
  request.frames = 3;
  CHECK_FALSE(RecordOni(request).ok());
  request.frames = 0;
  CHECK(RecordOni(request).status().code() == StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace depthcap
