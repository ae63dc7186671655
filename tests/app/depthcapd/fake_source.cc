#include "tests/app/depthcapd/fake_source.h"

#include <chrono>
#include <thread>

namespace depthcap::testing {
namespace {

class FakeSource : public daemon::CaptureSource {
 public:
  explicit FakeSource(std::shared_ptr<FakeCamera> c) : camera_(std::move(c)) {}
  Result<DepthFrame> Next() override {
    if (delivered_ >= camera_->frames_per_open) return Status::NotFound("fake: end of stream");
    DepthFrame f = camera_->frame;
    f.frame_number = ++delivered_;
    f.capture_time_us = static_cast<int64_t>(delivered_) * 33333;
    return f;
  }
  std::string description() const override { return "fake camera"; }
  double fps() const override { return 30; }
  bool ended() const override { return camera_->recording && delivered_ >= camera_->frames_per_open; }

 private:
  std::shared_ptr<FakeCamera> camera_;
  size_t delivered_ = 0;
};

}  // namespace

daemon::SourceOpener FakeOpener(std::shared_ptr<FakeCamera> camera) {
  return [camera]() -> Result<std::unique_ptr<daemon::CaptureSource>> {
    if (!camera->plugged) {
      ++camera->opens;
      return Status::NotFound("fake: no device");
    }
    if (camera->opens++ >= camera->opens_allowed) {
      if (camera->stuck_open_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(camera->stuck_open_ms));
      return Status::NotFound("fake: no device");
    }
    return std::unique_ptr<daemon::CaptureSource>(new FakeSource(camera));
  };
}

}  // namespace depthcap::testing
