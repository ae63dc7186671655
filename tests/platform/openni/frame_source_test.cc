// The frame source reading the virtual camera directly, through Debian's OpenNI2 and
// our driver: frames in order, timestamps at the rate, pixels as generated.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "platform/openni/frame_source.h"
#include "platform/openni/runtime.h"
#include "tests/platform/openni/test_recordings.h"

namespace depthcap {
namespace {

TEST_CASE("the private OpenNI2 folder lists our driver and the synthetic default device first") {
  OpenNiRuntime runtime;
  REQUIRE(runtime.status().ok());
  const std::vector<std::string> drivers = ListOpenNiDriverFiles();
  REQUIRE(std::find(drivers.begin(), drivers.end(), "libDepthcapVirtual.so.0") != drivers.end());
  const std::vector<OpenNiDeviceInfo> devices = ListOpenNiDevices();
  REQUIRE(!devices.empty());
  CHECK(devices[0].uri == "depthcap-virtual://synthetic");
  CHECK(devices[0].vendor == "depthcap");
}

TEST_CASE("the virtual camera plays a raw folder in order, at its rate, pixel-exact, and ends with loop=0") {
  const int kFrames = 5;
  const std::string dir = testing::WriteGeneratedFrames(kFrames);
  auto source = OpenNiFrameSource::Open(testing::RawUri(dir, "&loop=0&fps=30"));
  REQUIRE(source.ok());
  const FrameSourceInfo& info = (*source)->info();
  CHECK(info.width == testing::kRawWidth);
  CHECK(info.height == testing::kRawHeight);
  CHECK(info.fps == 30);
  CHECK(info.frame_count == kFrames);
  CHECK_FALSE(info.is_file);
  std::vector<DepthFrame> frames;
  for (int attempt = 0; attempt < 3 * kFrames && !(*source)->finished(); ++attempt) {
    Result<DepthFrame> f = (*source)->Next();
    REQUIRE(f.ok());
    frames.push_back(std::move(*f));
  }
  CHECK((*source)->finished());
  REQUIRE(frames.size() >= 2);
  for (size_t j = 0; j < frames.size(); ++j) {
    const DepthFrame& f = frames[j];
    const int i = static_cast<int>(f.frame_number) - 1;  // the device counts from 1
    REQUIRE(i >= 0);
    REQUIRE(i < kFrames);
    if (j > 0) CHECK(f.frame_number > frames[j - 1].frame_number);
    CHECK(f.capture_time_us == static_cast<int64_t>(std::llround(i * 1e6 / 30)));
    int mismatches = 0;
    for (int v = 0; v < f.height; ++v) {
      for (int u = 0; u < f.width; ++u) mismatches += f.at(u, v) != testing::GeneratedDepth(i, u, v);
    }
    CHECK(mismatches == 0);
    CHECK(f.intrinsics.fx == Approx(571.0).epsilon(0.01));
  }
  CHECK(frames.back().frame_number == kFrames);
  CHECK_FALSE((*source)->Next().ok());
}

TEST_CASE("the synthetic performer is a live 320x240 camera at 30 fps with a person in view") {
  auto source = OpenNiFrameSource::Open("depthcap-virtual://synthetic?motion=squat&seed=3");
  REQUIRE(source.ok());
  CHECK((*source)->info().width == 320);
  CHECK((*source)->info().fps == 30);
  CHECK((*source)->info().frame_count == 0);  // loops forever
  Result<DepthFrame> a = (*source)->Next();
  Result<DepthFrame> b = (*source)->Next();
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->frame_number > a->frame_number);
  const auto nominal = [](uint64_t index) { return std::llround(static_cast<double>(index - 1) * 1e6 / 30); };
  CHECK(a->capture_time_us == nominal(a->frame_number));
  CHECK(b->capture_time_us == nominal(b->frame_number));
  size_t near = 0;
  for (uint16_t d : a->depth_mm) near += d > 0 && d < 3000;
  CHECK(near > 1000);  // the performer at 2.5 m
}

}  // namespace
}  // namespace depthcap
