#include "platform/kinect/kinect_stream.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "platform/kinect/fakenect_dump.h"
#include "platform/kinect/kinect_device.h"
#include "platform/onidriver/property_answer.h"

namespace depthcap::kinect {
namespace {

using onidriver::AnswerProperty;

float FieldOfView(int pixels, double focal_px) {
  return static_cast<float>(2.0 * std::atan(0.5 * static_cast<double>(pixels) / focal_px));
}

}  // namespace

KinectDepthStream::KinectDepthStream(KinectDevice& device, const RawToMmTable& table, double focal_px)
    : device_(device), table_(table), focal_px_(focal_px) {}

KinectDepthStream::~KinectDepthStream() { stop(); }

OniVideoMode KinectDepthStream::VideoMode() {
  OniVideoMode mode{};
  mode.pixelFormat = ONI_PIXEL_FORMAT_DEPTH_1_MM;
  mode.resolutionX = kWidth;
  mode.resolutionY = kHeight;
  mode.fps = kFps;
  return mode;
}

int KinectDepthStream::getRequiredFrameSize() { return kWidth * kHeight * static_cast<int>(sizeof(OniDepthPixel)); }

OniStatus KinectDepthStream::start() {
  if (started_.load()) return ONI_STATUS_OK;
  frames_ = 0;
  ticks_ = 0;
  const Status status = device_.StartDepth(this);
  if (!status.ok()) {
    std::fprintf(stderr, "depthcap kinect driver: %s\n", status.message().c_str());  // streams have no error logger
    return ONI_STATUS_ERROR;
  }
  started_.store(true);
  return ONI_STATUS_OK;
}

void KinectDepthStream::stop() {
  if (!started_.exchange(false)) return;
  device_.StopDepth();
}

uint64_t KinectDepthStream::TimestampUs(uint32_t device_timestamp) {
  if (frames_ > 0) ticks_ += static_cast<uint32_t>(device_timestamp - last_timestamp_);  // modulo 2^32: the wrap
  last_timestamp_ = device_timestamp;
  return (ticks_ * 1000000u + kTimestampHz / 2) / kTimestampHz;
}

void KinectDepthStream::Deliver(const uint16_t* raw, uint32_t device_timestamp) {
  const uint64_t timestamp_us = TimestampUs(device_timestamp);
  ++frames_;
  OniFrame* frame = getServices().acquireFrame();
  if (frame == nullptr) return;
  auto* out = static_cast<OniDepthPixel*>(frame->data);
  const bool mirrored = mirrored_.load();
  for (int v = 0; v < kHeight; ++v) {
    const uint16_t* row = raw + static_cast<size_t>(v) * kWidth;
    OniDepthPixel* dst = out + static_cast<size_t>(v) * kWidth;
    for (int u = 0; u < kWidth; ++u) {
      const uint16_t value = row[mirrored ? kWidth - 1 - u : u];
      dst[u] = value < table_.size() ? table_[value] : 0;  // > 11 bits: no reading
    }
  }
  frame->dataSize = getRequiredFrameSize();
  frame->sensorType = ONI_SENSOR_DEPTH;
  frame->timestamp = timestamp_us;
  frame->frameIndex = static_cast<int>(frames_);
  frame->width = kWidth;
  frame->height = kHeight;
  frame->videoMode = VideoMode();
  frame->croppingEnabled = FALSE;
  frame->cropOriginX = 0;
  frame->cropOriginY = 0;
  frame->stride = kWidth * static_cast<int>(sizeof(OniDepthPixel));
  raiseNewFrame(frame);
  getServices().releaseFrame(frame);
}

OniBool KinectDepthStream::isPropertySupported(int propertyId) {
  switch (propertyId) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
    case ONI_STREAM_PROPERTY_CROPPING:
    case ONI_STREAM_PROPERTY_STRIDE:
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
    case ONI_STREAM_PROPERTY_MAX_VALUE:
    case ONI_STREAM_PROPERTY_MIN_VALUE:
    case ONI_STREAM_PROPERTY_MIRRORING: return TRUE;
    default: return FALSE;
  }
}

OniStatus KinectDepthStream::getProperty(int propertyId, void* data, int* size) {
  switch (propertyId) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE: return AnswerProperty(VideoMode(), data, size);
    case ONI_STREAM_PROPERTY_CROPPING: return AnswerProperty(OniCropping{FALSE, 0, 0, kWidth, kHeight}, data, size);
    case ONI_STREAM_PROPERTY_STRIDE:
      return AnswerProperty(kWidth * static_cast<int>(sizeof(OniDepthPixel)), data, size);
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV: return AnswerProperty(FieldOfView(kWidth, focal_px_), data, size);
    case ONI_STREAM_PROPERTY_VERTICAL_FOV: return AnswerProperty(FieldOfView(kHeight, focal_px_), data, size);
    case ONI_STREAM_PROPERTY_MAX_VALUE: return AnswerProperty(static_cast<int>(kMaxDepthMm), data, size);
    case ONI_STREAM_PROPERTY_MIN_VALUE: return AnswerProperty(0, data, size);
    case ONI_STREAM_PROPERTY_MIRRORING: return AnswerProperty(OniBool{mirrored_.load() ? TRUE : FALSE}, data, size);
    default: return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus KinectDepthStream::setProperty(int propertyId, const void* data, int size) {
  return onidriver::SetFixedModeProperty(propertyId, data, size, VideoMode(), isPropertySupported(propertyId),
                                         &mirrored_);
}

}  // namespace depthcap::kinect
