// The Kinect v1's depth stream, as an OpenNI2 driver stream.
//
// Frames: 640x480 DEPTH_1_MM at 30 fps, converted from libfreenect's 11-bit raw
// values by the device's table (raw_depth.h). Timestamp: the Kinect's 32-bit 60 MHz
// frame counter, unwrapped and counted from the stream's first frame, in
// microseconds (0, 33333, 66667, ...); frameIndex counts delivered frames from 1.
//
// Properties (those openni::Recorder records and the OniFile player needs, and what
// platform/openni's frame source reads): VIDEO_MODE (get; set only to the one mode),
// CROPPING (reported disabled; enabling refused), STRIDE, HORIZONTAL_FOV /
// VERTICAL_FOV (radians, from the device's focal length), MAX_VALUE / MIN_VALUE (mm),
// MIRRORING (get/set: flips columns). No NUMBER_OF_FRAMES: a camera is live.
//
// Thread-safety: OpenNI2 calls properties and start/stop from its threads; Deliver()
// runs on the device's event thread between start() and stop().
#pragma once

#include <atomic>
#include <cstdint>

#include <Driver/OniDriverAPI.h>

#include "platform/kinect/raw_depth.h"

namespace depthcap::kinect {

class KinectDevice;

class KinectDepthStream : public oni::driver::StreamBase {
 public:
  KinectDepthStream(KinectDevice& device, const RawToMmTable& table, double focal_px);
  ~KinectDepthStream() override;

  OniStatus start() override;
  void stop() override;

  OniStatus getProperty(int propertyId, void* data, int* pDataSize) override;
  OniStatus setProperty(int propertyId, const void* data, int dataSize) override;
  OniBool isPropertySupported(int propertyId) override;
  int getRequiredFrameSize() override;

  static OniVideoMode VideoMode();

  // One raw 640x480 frame from libfreenect's depth callback (event thread).
  void Deliver(const uint16_t* raw, uint32_t device_timestamp);

 private:
  uint64_t TimestampUs(uint32_t device_timestamp);

  KinectDevice& device_;
  const RawToMmTable& table_;
  const double focal_px_;
  std::atomic<bool> mirrored_{false};
  std::atomic<bool> started_{false};
  // Event thread only (reset by start() before the thread runs).
  uint64_t frames_ = 0;
  uint32_t last_timestamp_ = 0;
  uint64_t ticks_ = 0;  // 60 MHz ticks since the first frame
};

}  // namespace depthcap::kinect
