#include <catch2/catch.hpp>

#include "app/depthcapd/backoff.h"
#include "app/depthcapd/capture.h"
#include "tests/app/depthcapd/fake_source.h"

using namespace depthcap;
using namespace depthcap::daemon;
using namespace std::chrono_literals;

TEST_CASE("back-off doubles from min to max and starts over after a success", "[daemon][capture]") {
  ReconnectBackoff b(0.5, 3);
  CHECK(b.Next() == 0.5);
  CHECK(b.Next() == 1.0);
  CHECK(b.Next() == 2.0);
  CHECK(b.Next() == 3.0);
  CHECK(b.Next() == 3.0);
  b.Reset();
  CHECK(b.Next() == 0.5);
  ReconnectBackoff zero(0, 0);
  CHECK(zero.Next() > 0);  // never a busy loop
}

namespace {

// Every frame delivered (deterministic), a lost source reopened within 20 ms.
CaptureOptions DeterministicQuickReopen() {
  CaptureOptions options;
  options.reconnect_min_s = 0.01;
  options.reconnect_max_s = 0.02;
  options.deterministic = true;
  return options;
}

}  // namespace

TEST_CASE("a source that ends is reopened and frames resume", "[daemon][capture]") {
  auto camera = std::make_shared<testing::FakeCamera>();
  camera->frames_per_open = 3;
  FrameMailbox box;
  CaptureThread capture(testing::FakeOpener(camera), DeterministicQuickReopen(), &box);
  capture.Start();
  std::vector<uint64_t> numbers;
  for (int guard = 0; numbers.size() < 9 && guard < 10000; ++guard) {
    if (auto f = box.Take(10ms)) numbers.push_back(f->frame.frame_number);
  }
  const CaptureStatus s = capture.status();
  capture.Stop();
  REQUIRE(numbers.size() == 9);
  CHECK(numbers == std::vector<uint64_t>{1, 2, 3, 1, 2, 3, 1, 2, 3});
  CHECK(s.opened >= 3);
  CHECK(s.lost >= 2);
  CHECK(box.dropped() == 0);
  CHECK(capture.status().state == CameraState::kStopped);
}

TEST_CASE("a recording that ends is not reopened: the state is 'ended'", "[daemon][capture]") {
  auto camera = std::make_shared<testing::FakeCamera>();
  camera->frames_per_open = 3;
  camera->recording = true;
  FrameMailbox box;
  CaptureThread capture(testing::FakeOpener(camera), DeterministicQuickReopen(), &box);
  capture.Start();
  std::vector<uint64_t> numbers;
  for (int guard = 0; capture.status().state != CameraState::kEnded && guard < 1000; ++guard) {
    if (auto f = box.Take(10ms)) numbers.push_back(f->frame.frame_number);
  }
  for (int guard = 0; guard < 10; ++guard) {  // a reopen would deliver more within this
    if (auto f = box.Take(10ms)) numbers.push_back(f->frame.frame_number);
  }
  const CaptureStatus s = capture.status();
  capture.Stop();
  CHECK(numbers == std::vector<uint64_t>{1, 2, 3});
  CHECK(s.state == CameraState::kEnded);
  CHECK(s.detail == "fake camera: the recording ended");
  CHECK(camera->opens == 1);
  CHECK(s.lost == 0);
}

TEST_CASE("a camera that never opens stays 'starting', retries, and stops when asked", "[daemon][capture]") {
  auto camera = std::make_shared<testing::FakeCamera>();
  camera->opens_allowed = 0;
  FrameMailbox box;
  CaptureOptions options;
  options.reconnect_min_s = 0.01;
  options.reconnect_max_s = 0.01;
  CaptureThread capture(testing::FakeOpener(camera), options, &box);
  capture.Start();
  for (int guard = 0; camera->opens < 3 && guard < 1000; ++guard) box.Take(10ms);
  const CaptureStatus s = capture.status();
  CHECK(s.state == CameraState::kStarting);
  CHECK(s.detail.find("no device") != std::string::npos);
  capture.Stop();
  CHECK(camera->opens >= 3);
}

TEST_CASE("a long back-off is interrupted by Stop and cut short by a device arrival", "[daemon][capture]") {
  auto camera = std::make_shared<testing::FakeCamera>();
  camera->frames_per_open = 1;
  FrameMailbox box;
  CaptureOptions options;
  options.reconnect_min_s = 3600;  // an hour: only an arrival or a stop ends it
  options.reconnect_max_s = 3600;
  CaptureThread capture(testing::FakeOpener(camera), options, &box);
  capture.Start();
  for (int guard = 0; capture.status().state != CameraState::kReconnecting && guard < 1000; ++guard) box.Take(10ms);
  REQUIRE(capture.status().state == CameraState::kReconnecting);
  CHECK(camera->opens == 1);
  capture.DeviceArrived();
  for (int guard = 0; camera->opens < 2 && guard < 1000; ++guard) box.Take(10ms);
  CHECK(camera->opens == 2);
  capture.Stop();  // in the hour-long wait again: returns at once
  CHECK(capture.status().state == CameraState::kStopped);
}

TEST_CASE("a removed device is a lost camera at once", "[daemon][capture]") {
  auto camera = std::make_shared<testing::FakeCamera>();
  camera->frames_per_open = 1000000;
  FrameMailbox box;
  CaptureOptions options;
  options.reconnect_min_s = 3600;
  CaptureThread capture(testing::FakeOpener(camera), options, &box);
  capture.Start();
  bool got = false;
  for (int guard = 0; !got && guard < 1000; ++guard) got = box.Take(10ms).has_value();
  REQUIRE(got);
  capture.DeviceRemoved();
  for (int guard = 0; capture.status().state != CameraState::kReconnecting && guard < 1000; ++guard) box.Take(10ms);
  const CaptureStatus s = capture.status();
  CHECK(s.state == CameraState::kReconnecting);
  CHECK(s.detail.find("removed") != std::string::npos);
  capture.Stop();
}

TEST_CASE("under overload frames are dropped and counted, never queued", "[daemon][capture]") {
  auto camera = std::make_shared<testing::FakeCamera>();
  camera->frames_per_open = 2000;
  camera->opens_allowed = 1;
  FrameMailbox box;
  CaptureOptions options;
  options.reconnect_min_s = 3600;
  CaptureThread capture(testing::FakeOpener(camera), options, &box);
  capture.Start();
  // A consumer far slower than the source: one frame now and then.
  uint64_t taken = 0, last = 0;
  bool increasing = true;
  for (int guard = 0; capture.status().state != CameraState::kReconnecting && guard < 100000; ++guard) {
    if (auto f = box.Take(1ms)) {
      increasing = increasing && f->frame.frame_number > last;
      last = f->frame.frame_number;
      ++taken;
    }
    std::this_thread::sleep_for(1ms);
  }
  while (auto f = box.Take(0ms)) ++taken;
  capture.Stop();
  CHECK(increasing);
  CHECK(taken + box.dropped() == 2000);
  CHECK(box.dropped() > 0);
}
