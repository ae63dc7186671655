#include "platform/virtualcam/virtual_stream.h"

#include <algorithm>
#include <cmath>

#include "platform/onidriver/property_answer.h"

namespace depthcap::virtualcam {
namespace {

constexpr int kMaxDepthMm = 10000;

onidriver::DepthStreamShape ShapeOf(const FrameProvider& provider) {
  return {provider.width(),         provider.height(),        static_cast<int>(std::lround(provider.fps())),
          provider.intrinsics().fx, provider.intrinsics().fy, kMaxDepthMm};
}

}  // namespace

VirtualDepthStream::VirtualDepthStream(const FrameProvider& provider, bool loop)
    : FixedModeDepthStream(ShapeOf(provider)), provider_(provider), loop_(loop) {}

VirtualDepthStream::~VirtualDepthStream() { stop(); }

OniStatus VirtualDepthStream::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (thread_.joinable()) return ONI_STATUS_OK;
  stopping_ = false;
  thread_ = std::thread([this] { Deliver(); });
  return ONI_STATUS_OK;
}

void VirtualDepthStream::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

bool VirtualDepthStream::SleepUntil(std::chrono::steady_clock::time_point when) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_until(lock, when, [this] { return stopping_; });
  return !stopping_;
}

void VirtualDepthStream::Deliver() {
  const auto start = std::chrono::steady_clock::now();
  const double period_us = 1e6 / provider_.fps();
  const uint64_t pass = provider_.frame_count();
  for (uint64_t k = 0; loop_ || k < pass; ++k) {
    const auto due = start + std::chrono::microseconds(std::llround(static_cast<double>(k) * period_us));
    if (!SleepUntil(due)) return;
    SendFrame(k);
  }
}

void VirtualDepthStream::SendFrame(uint64_t k) {
  const DepthFrame source = provider_.Frame(static_cast<size_t>(k % provider_.frame_count()));
  OniFrame* frame = getServices().acquireFrame();
  if (frame == nullptr) return;
  const int w = provider_.width(), h = provider_.height();
  auto* out = static_cast<OniDepthPixel*>(frame->data);
  for (int v = 0; v < h; ++v) {
    const uint16_t* row = source.depth_mm.data() + static_cast<size_t>(v) * static_cast<size_t>(w);
    OniDepthPixel* dst = out + static_cast<size_t>(v) * static_cast<size_t>(w);
    if (mirrored()) {
      std::reverse_copy(row, row + w, dst);
    } else {
      std::copy(row, row + w, dst);
    }
  }
  PublishFrame(frame, static_cast<uint64_t>(std::llround(static_cast<double>(k) * 1e6 / provider_.fps())),
               static_cast<int>(k + 1));
}

OniBool VirtualDepthStream::isPropertySupported(int propertyId) {
  return propertyId == ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES || FixedModeDepthStream::isPropertySupported(propertyId);
}

OniStatus VirtualDepthStream::getProperty(int propertyId, void* data, int* size) {
  if (propertyId == ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES)
    return onidriver::AnswerProperty(loop_ ? 0 : static_cast<int>(provider_.frame_count()), data, size);
  return FixedModeDepthStream::getProperty(propertyId, data, size);
}

}  // namespace depthcap::virtualcam
