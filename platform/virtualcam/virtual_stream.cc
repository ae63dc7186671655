#include "platform/virtualcam/virtual_stream.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "platform/onidriver/property_answer.h"

namespace depthcap::virtualcam {

using onidriver::AnswerProperty;

namespace {

constexpr int kMaxDepthMm = 10000;

float FieldOfView(int pixels, double focal_px) {
  return static_cast<float>(2.0 * std::atan(0.5 * static_cast<double>(pixels) / focal_px));
}

}  // namespace

VirtualDepthStream::VirtualDepthStream(const FrameProvider& provider, bool loop) : provider_(provider), loop_(loop) {}

VirtualDepthStream::~VirtualDepthStream() { stop(); }

OniVideoMode VirtualDepthStream::videoMode() const {
  OniVideoMode mode{};
  mode.pixelFormat = ONI_PIXEL_FORMAT_DEPTH_1_MM;
  mode.resolutionX = provider_.width();
  mode.resolutionY = provider_.height();
  mode.fps = static_cast<int>(std::lround(provider_.fps()));
  return mode;
}

int VirtualDepthStream::getRequiredFrameSize() {
  return provider_.width() * provider_.height() * static_cast<int>(sizeof(OniDepthPixel));
}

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
    if (mirrored_.load()) {
      std::reverse_copy(row, row + w, dst);
    } else {
      std::copy(row, row + w, dst);
    }
  }
  frame->dataSize = getRequiredFrameSize();
  frame->sensorType = ONI_SENSOR_DEPTH;
  frame->timestamp = static_cast<uint64_t>(std::llround(static_cast<double>(k) * 1e6 / provider_.fps()));
  frame->frameIndex = static_cast<int>(k + 1);
  frame->width = w;
  frame->height = h;
  frame->videoMode = videoMode();
  frame->croppingEnabled = FALSE;
  frame->cropOriginX = 0;
  frame->cropOriginY = 0;
  frame->stride = w * static_cast<int>(sizeof(OniDepthPixel));
  raiseNewFrame(frame);
  getServices().releaseFrame(frame);
}

OniBool VirtualDepthStream::isPropertySupported(int propertyId) {
  switch (propertyId) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
    case ONI_STREAM_PROPERTY_CROPPING:
    case ONI_STREAM_PROPERTY_STRIDE:
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
    case ONI_STREAM_PROPERTY_MAX_VALUE:
    case ONI_STREAM_PROPERTY_MIN_VALUE:
    case ONI_STREAM_PROPERTY_MIRRORING:
    case ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES: return TRUE;
    default: return FALSE;
  }
}

OniStatus VirtualDepthStream::getProperty(int propertyId, void* data, int* size) {
  switch (propertyId) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE: return AnswerProperty(videoMode(), data, size);
    case ONI_STREAM_PROPERTY_CROPPING:
      return AnswerProperty(OniCropping{FALSE, 0, 0, provider_.width(), provider_.height()}, data, size);
    case ONI_STREAM_PROPERTY_STRIDE:
      return AnswerProperty(provider_.width() * static_cast<int>(sizeof(OniDepthPixel)), data, size);
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
      return AnswerProperty(FieldOfView(provider_.width(), provider_.intrinsics().fx), data, size);
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
      return AnswerProperty(FieldOfView(provider_.height(), provider_.intrinsics().fy), data, size);
    case ONI_STREAM_PROPERTY_MAX_VALUE: return AnswerProperty(kMaxDepthMm, data, size);
    case ONI_STREAM_PROPERTY_MIN_VALUE: return AnswerProperty(0, data, size);
    case ONI_STREAM_PROPERTY_MIRRORING: return AnswerProperty(OniBool{mirrored_.load() ? TRUE : FALSE}, data, size);
    case ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES:
      return AnswerProperty(loop_ ? 0 : static_cast<int>(provider_.frame_count()), data, size);
    default: return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus VirtualDepthStream::setProperty(int propertyId, const void* data, int size) {
  return onidriver::SetFixedModeProperty(propertyId, data, size, videoMode(), isPropertySupported(propertyId),
                                         &mirrored_);
}

}  // namespace depthcap::virtualcam
