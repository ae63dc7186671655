#include "platform/kinect/kinect_stream.h"

#include <cstdio>

#include "platform/kinect/fakenect_dump.h"
#include "platform/kinect/kinect_device.h"

namespace depthcap::kinect {

KinectDepthStream::KinectDepthStream(KinectDevice& device, const RawToMmTable& table, double focal_px)
    : FixedModeDepthStream({kWidth, kHeight, kFps, focal_px, focal_px, kMaxDepthMm}), device_(device), table_(table) {}

KinectDepthStream::~KinectDepthStream() { stop(); }

OniVideoMode KinectDepthStream::VideoMode() { return onidriver::DepthVideoMode(kWidth, kHeight, kFps); }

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
  const bool mirrored = this->mirrored();
  for (int v = 0; v < kHeight; ++v) {
    const uint16_t* row = raw + static_cast<size_t>(v) * kWidth;
    OniDepthPixel* dst = out + static_cast<size_t>(v) * kWidth;
    for (int u = 0; u < kWidth; ++u) {
      const uint16_t value = row[mirrored ? kWidth - 1 - u : u];
      dst[u] = value < table_.size() ? table_[value] : 0;  // > 11 bits: no reading
    }
  }
  PublishFrame(frame, timestamp_us, static_cast<int>(frames_));
}

}  // namespace depthcap::kinect
