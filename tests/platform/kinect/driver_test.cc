// The Kinect v1 driver (libDepthcapKinect.so.0) through Debian's real OpenNI2 and
// libfreenect's replay library, fakenect, playing dumps of the synthetic performer.
// The test process runs with fakenect first on LD_LIBRARY_PATH (tests/platform/kinect/
// CMakeLists.txt); every OpenNI2 session runs in a child process (fakenect_child.h).
#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <OpenNI.h>

#include "platform/kinect/raw_depth.h"
#include "platform/openni/frame_source.h"
#include "platform/openni/recorder.h"
#include "platform/openni/runtime.h"
#include "tests/platform/kinect/fakenect_child.h"
#include "tests/platform/kinect/performer_dump.h"

namespace depthcap {
namespace {

using testing::ChildReport;
using testing::Reporter;
using testing::RunInChild;

constexpr const char* kUri = "freenect://0";

std::string Str(double v) { return std::to_string(v); }

// Reads the source until it fails (bounded); reports what came and how it ended.
void ReadAll(OpenNiFrameSource& source, size_t limit, std::vector<DepthFrame>* frames,
             std::vector<std::chrono::steady_clock::time_point>* arrivals, const Reporter& report) {
  for (size_t i = 0; i < limit; ++i) {
    Result<DepthFrame> f = source.Next();
    if (!f.ok()) {
      report("end_code", StatusCodeName(f.status().code()));
      report("end_message", f.status().message());
      return;
    }
    if (arrivals != nullptr) arrivals->push_back(std::chrono::steady_clock::now());
    frames->push_back(std::move(*f));
  }
}

TEST_CASE("the driver binds every libfreenect symbol it uses under fakenect") {
  const ChildReport r = RunInChild("", [](const Reporter& report) {
    void* h = dlopen(DEPTHCAP_KINECT_DRIVER, RTLD_NOW | RTLD_LOCAL);
    report("loaded", h != nullptr ? "yes" : dlerror());
    Dl_info info{};
    void* init = h != nullptr ? dlsym(RTLD_DEFAULT, "freenect_init") : nullptr;
    report("fakenect_first", getenv("LD_LIBRARY_PATH") != nullptr ? getenv("LD_LIBRARY_PATH") : "");
    if (init != nullptr && dladdr(init, &info) != 0) report("freenect_from", info.dli_fname);
  });
  INFO(r.Text());
  REQUIRE(r.exit_code == 0);
  CHECK(r.Get("loaded") == "yes");
  CHECK(r.Get("fakenect_first").find("fakenect") != std::string::npos);
}

TEST_CASE("OpenNI2 lists the Kinect driver and the replayed Kinect as freenect://0") {
  const testing::PerformerDump dump = testing::MakePerformerDump("list", 3, 30);
  REQUIRE(dump.depth.size() == 3);
  const ChildReport r = RunInChild(dump.dir, [](const Reporter& report) {
    OpenNiRuntime runtime;
    report("runtime", runtime.status().ok() ? "ok" : runtime.status().ToString());
    const std::vector<std::string> drivers = ListOpenNiDriverFiles();
    report("driver",
           std::find(drivers.begin(), drivers.end(), "libDepthcapKinect.so.0") != drivers.end() ? "yes" : "no");
    for (const OpenNiDeviceInfo& d : ListOpenNiDevices()) {
      if (d.uri != kUri) continue;
      report("name", d.name);
      report("vendor", d.vendor);
      report("usb", std::to_string(d.usb_vendor_id) + ":" + std::to_string(d.usb_product_id));
    }
  });
  INFO(r.Text());
  std::filesystem::remove_all(dump.dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.Get("runtime") == "ok");
  CHECK(r.Get("driver") == "yes");
  CHECK(r.Get("name") == "Kinect v1 (fakenect replay)");
  CHECK(r.Get("vendor") == "Microsoft");
  CHECK(r.Get("usb") == std::to_string(0x045e) + ":" + std::to_string(0x02ae));
}

TEST_CASE("every frame of a dump arrives in order, in mm within the 11-bit quantisation of the performer's depth") {
  const int kFrames = 20;
  const double kFps = 10;  // frames far apart: a busy test machine cannot make the reader miss one
  const testing::PerformerDump dump = testing::MakePerformerDump("frames", kFrames, kFps);
  REQUIRE(dump.depth.size() == kFrames);
  const ChildReport r = RunInChild(dump.dir, [&](const Reporter& report) {
    OpenNiRuntime runtime;
    FrameSourceOptions options;
    options.timeout_ms = 1500;
    Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(kUri, options);
    report("open", source.ok() ? "ok" : source.status().ToString());
    if (!source.ok()) return;
    const FrameSourceInfo& info = (*source)->info();
    report("mode", std::to_string(info.width) + "x" + std::to_string(info.height) + "@" + Str(info.fps));
    std::vector<DepthFrame> frames;
    ReadAll(**source, 3 * kFrames, &frames, nullptr, report);
    report("frames", std::to_string(frames.size()));
    long violations = 0, compared = 0, order_errors = 0, stamp_errors = 0;
    int max_error = 0;
    double mean_sum = 0;
    // Fakenect hands over the dump's first frame at once, while OpenNI2 is still
    // starting the stream, and OpenNI2 drops a frame delivered then: the reading may
    // begin at the second frame. The driver numbers the frames it was given, so a
    // frame's number names its dump frame.
    const uint64_t first = frames.empty() ? 1 : frames[0].frame_number;
    report("first", std::to_string(first));
    for (size_t k = 0; k < frames.size(); ++k) {
      const uint64_t index = first - 1 + k;  // the dump frame this one must be
      if (frames[k].frame_number != index + 1 || index >= dump.depth.size()) {
        ++order_errors;
        continue;
      }
      if (frames[k].capture_time_us != static_cast<int64_t>(std::llround(static_cast<double>(index) * 1e6 / kFps)))
        ++stamp_errors;
      const testing::DepthComparison c = testing::CompareDepth(frames[k], dump.depth[index]);
      if (c.violations > 0 && violations == 0)
        report("first_violation", "frame " + std::to_string(k) + " " + c.first_violation);
      violations += c.violations;
      compared += c.compared;
      max_error = std::max(max_error, c.max_error_mm);
      mean_sum += c.mean_error_mm;
    }
    report("order_errors", std::to_string(order_errors));
    report("stamp_errors", std::to_string(stamp_errors));
    report("violations", std::to_string(violations));
    report("compared", std::to_string(compared));
    report("max_error_mm", std::to_string(max_error));
    report("mean_error_mm", Str(frames.empty() ? 0 : mean_sum / static_cast<double>(frames.size())));
    if (!frames.empty()) report("fx", Str(frames[0].intrinsics.fx));
  });
  INFO(r.Text());
  std::filesystem::remove_all(dump.dir);
  REQUIRE(r.exit_code == 0);
  REQUIRE(r.Get("open") == "ok");
  CHECK(r.Get("mode") == "640x480@30.000000");
  CHECK(r.Number("first") <= 2);
  CHECK(r.Number("frames") == kFrames + 1 - r.Number("first"));  // every frame from the first to the last
  CHECK(r.Number("order_errors") == 0);
  CHECK(r.Number("stamp_errors") == 0);
  CHECK(r.Number("violations") == 0);
  CHECK(r.Number("compared") > (kFrames - 1) * 640L * 480L / 2);
  CHECK(r.Get("end_code") == "I/O error");  // no frame after the last: the camera is gone
  CHECK(std::stod(r.Get("fx")) == Approx(kinect::FocalLengthPx(kinect::DepthParameters::Nominal())).epsilon(1e-4));
  WARN("depth through the driver vs the performer: max " << r.Get("max_error_mm") << " mm, mean "
                                                         << r.Get("mean_error_mm") << " mm per pixel");
}

TEST_CASE("a 30 fps dump plays at its rate: frame timestamps on its grid, no faster than recorded") {
  const int kFrames = 30;
  const testing::PerformerDump dump = testing::MakePerformerDump("rate", kFrames, 30);
  REQUIRE(dump.depth.size() == kFrames);
  const ChildReport r = RunInChild(dump.dir, [&](const Reporter& report) {
    OpenNiRuntime runtime;
    FrameSourceOptions options;
    options.timeout_ms = 1000;
    Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(kUri, options);
    if (!source.ok()) return report("open", source.status().ToString());
    std::vector<DepthFrame> frames;
    std::vector<std::chrono::steady_clock::time_point> arrivals;
    ReadAll(**source, 3 * kFrames, &frames, &arrivals, report);
    long not_increasing = 0, off_grid = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (i > 0 && frames[i].frame_number <= frames[i - 1].frame_number) ++not_increasing;
      const double k = static_cast<double>(frames[i].frame_number - 1);
      if (frames[i].capture_time_us != static_cast<int64_t>(std::llround(k * 1e6 / 30))) ++off_grid;
    }
    report("received", std::to_string(frames.size()));
    report("not_increasing", std::to_string(not_increasing));
    report("off_grid", std::to_string(off_grid));
    if (frames.size() < 2) return;
    report("index_span", std::to_string(frames.back().frame_number - frames.front().frame_number));
    report("elapsed_us",
           std::to_string(
               std::chrono::duration_cast<std::chrono::microseconds>(arrivals.back() - arrivals.front()).count()));
  });
  INFO(r.Text());
  std::filesystem::remove_all(dump.dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.Number("received") >= 2);
  CHECK(r.Number("not_increasing") == 0);
  CHECK(r.Number("off_grid") == 0);
  CHECK(r.Number("index_span") > 0);
  // fakenect sleeps the recorded intervals: N frames apart take at least N / 30 s
  // (less 10% for the sleep's granularity); a slow machine only makes it longer.
  CHECK(static_cast<double>(r.Number("elapsed_us")) >= 0.9 * static_cast<double>(r.Number("index_span")) * 1e6 / 30);
  WARN("30 fps dump: " << r.Get("received") << " of " << kFrames << " frames read, " << r.Get("index_span")
                       << " frame periods in " << r.Get("elapsed_us") << " us");
}

class DisconnectSeen : public openni::OpenNI::DeviceDisconnectedListener {
 public:
  void onDeviceDisconnected(const openni::DeviceInfo* info) override {
    if (info != nullptr) uri_ = info->getUri();
    seen_.store(true);
  }
  bool seen() const { return seen_.load(); }
  const std::string& uri() const { return uri_; }

 private:
  std::atomic<bool> seen_{false};
  std::string uri_;
};

// No device-disconnected event: OpenNI2 2.2 could never open the URI again after one
// (platform/kinect/kinect_driver.cc), so depthcapd's reconnect would fail for good.
TEST_CASE("the end of the dump is a lost camera: no more frames, then a reopen that opens and ends again") {
  const testing::PerformerDump dump = testing::MakePerformerDump("loss", 5, 10);
  REQUIRE(dump.depth.size() == 5);
  const ChildReport r = RunInChild(dump.dir, [&](const Reporter& report) {
    OpenNiRuntime runtime;
    DisconnectSeen listener;
    openni::OpenNI::addDeviceDisconnectedListener(&listener);
    FrameSourceOptions options;
    options.timeout_ms = 1000;
    {
      Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(kUri, options);
      if (!source.ok()) return report("open", source.status().ToString());
      std::vector<DepthFrame> frames;
      ReadAll(**source, 20, &frames, nullptr, report);
      report("last_frame", frames.empty() ? "none" : std::to_string(frames.back().frame_number));
      report("disconnected", listener.seen() ? listener.uri() : "no");
    }
    Result<std::unique_ptr<OpenNiFrameSource>> again = OpenNiFrameSource::Open(kUri, options);
    report("reopen", again.ok() ? "ok" : again.status().ToString());
    if (again.ok()) {
      Result<DepthFrame> f = (*again)->Next();
      report("after_reopen", f.ok() ? "a frame" : StatusCodeName(f.status().code()));
    }
    openni::OpenNI::removeDeviceDisconnectedListener(&listener);
  });
  INFO(r.Text());
  std::filesystem::remove_all(dump.dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.Get("last_frame") == "5");
  CHECK(r.Get("end_code") == "I/O error");  // the frame source's time-out: depthcapd's camera loss
  CHECK(r.Get("disconnected") == "no");
  CHECK(r.Get("reopen") == "ok");
  CHECK(r.Get("after_reopen") == "I/O error");  // fakenect has nothing left to play
}

TEST_CASE("a missing or broken dump is an error naming it, not fakenect's exit(1)") {
  SECTION("FAKENECT_PATH unset") {
    const ChildReport r = RunInChild("", [](const Reporter& report) {
      OpenNiRuntime runtime;
      Result<std::unique_ptr<OpenNiFrameSource>> s = OpenNiFrameSource::Open(kUri);
      report("open", s.ok() ? "ok" : s.status().message());
    });
    REQUIRE(r.exit_code == 0);
    CHECK(r.Get("open").find("FAKENECT_PATH is not set") != std::string::npos);
  }
  SECTION("no such folder") {
    const ChildReport r = RunInChild("/nonexistent/kinect-dump", [](const Reporter& report) {
      OpenNiRuntime runtime;
      bool listed = false;
      for (const OpenNiDeviceInfo& d : ListOpenNiDevices()) listed = listed || d.uri == kUri;
      report("listed", listed ? "yes" : "no");
      Result<std::unique_ptr<OpenNiFrameSource>> s = OpenNiFrameSource::Open(kUri);
      report("open", s.ok() ? "ok" : s.status().message());
    });
    REQUIRE(r.exit_code == 0);
    CHECK(r.Get("listed") == "no");
    CHECK(r.Get("open").find("/nonexistent/kinect-dump") != std::string::npos);
  }
  SECTION("a truncated frame") {
    const testing::PerformerDump dump = testing::MakePerformerDump("truncated", 3, 30);
    REQUIRE(dump.depth.size() == 3);
    std::string victim;
    for (const auto& e : std::filesystem::directory_iterator(dump.dir)) {
      if (e.path().extension() == ".pgm") victim = e.path().filename().string();
    }
    std::filesystem::resize_file(dump.dir + "/" + victim, 1000);
    const ChildReport r = RunInChild(dump.dir, [](const Reporter& report) {
      OpenNiRuntime runtime;
      Result<std::unique_ptr<OpenNiFrameSource>> s = OpenNiFrameSource::Open(kUri);
      report("open", s.ok() ? "ok" : s.status().message());
    });
    std::filesystem::remove_all(dump.dir);
    REQUIRE(r.exit_code == 0);
    CHECK(r.Get("open").find(victim) != std::string::npos);
    CHECK(r.Get("open").find("1000 bytes") != std::string::npos);
  }
}

TEST_CASE("openni::Recorder records the Kinect stream and the .oni plays back the same depth") {
  const int kFrames = 12;
  const size_t kCodecTail = 4;
  const testing::PerformerDump dump = testing::MakePerformerDump("record", kFrames + 4, 10);
  REQUIRE(dump.depth.size() == kFrames + 4);
  const std::string oni = dump.dir + "/kinect.oni";
  const ChildReport r = RunInChild(dump.dir, [&](const Reporter& report) {
    RecordRequest request;
    request.uri = kUri;
    request.output_path = oni;
    request.frames = kFrames;
    Result<RecordReport> recorded = RecordOni(request);
    report("record", recorded.ok() ? "ok" : recorded.status().ToString());
    if (!recorded.ok()) return;
    report("in_file", std::to_string(recorded->frames_in_file));
    OpenNiRuntime runtime;
    Result<std::unique_ptr<OpenNiFrameSource>> player = OpenNiFrameSource::Open(oni);
    if (!player.ok()) return report("play", player.status().ToString());
    long violations = 0, played = 0;
    for (int i = 0; i < recorded->frames_in_file && !(*player)->finished(); ++i) {
      Result<DepthFrame> f = (*player)->Next();
      if (!f.ok()) break;
      const size_t k = static_cast<size_t>(f->frame_number - 1);  // the Kinect's frame index
      if (k >= dump.depth.size()) continue;
      // OpenNI2's 16z depth codec (the Recorder's, lossless otherwise) decodes the
      // last few pixels of some noisy frames as copies of the one before them: the
      // last kCodecTail pixels of a frame are left out (docs/kinect-v1.md).
      DepthFrame played_frame = std::move(*f);
      const size_t n = played_frame.depth_mm.size();
      for (size_t p = n - kCodecTail; p < n; ++p) played_frame.depth_mm[p] = dump.depth[k].depth_mm[p];
      const testing::DepthComparison c = testing::CompareDepth(played_frame, dump.depth[k]);
      if (c.violations > 0 && violations == 0)
        report("first_violation", "frame " + std::to_string(k) + " " + c.first_violation);
      violations += c.violations;
      ++played;
    }
    report("played", std::to_string(played));
    report("violations", std::to_string(violations));
  });
  INFO(r.Text());
  std::filesystem::remove_all(dump.dir);
  REQUIRE(r.exit_code == 0);
  REQUIRE(r.Get("record") == "ok");
  CHECK(r.Number("in_file") >= kFrames);
  CHECK(r.Number("played") == r.Number("in_file"));
  CHECK(r.Number("violations") == 0);
}

}  // namespace
}  // namespace depthcap
