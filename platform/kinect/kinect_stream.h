// The Kinect v1's depth stream, as an OpenNI2 driver stream.
//
// Frames: 640x480 DEPTH_1_MM at 30 fps, converted from libfreenect's 11-bit raw
// values by the device's table (raw_depth.h). Timestamp: the Kinect's 32-bit 60 MHz
// frame counter, unwrapped and counted from the stream's first frame, in
// microseconds (0, 33333, 66667, ...); frameIndex counts delivered frames from 1.
//
// Properties (those openni::Recorder records and the OniFile player needs, and what
// platform/openni's frame source reads): platform/onidriver/depth_stream.h's, the
// fields of view from the device's focal length, MAX_VALUE kMaxDepthMm, MIRRORING
// flipping columns. No NUMBER_OF_FRAMES: a camera is live.
//
// Thread-safety: OpenNI2 calls properties and start/stop from its threads; Deliver()
// runs on the device's event thread between start() and stop().
#pragma once

#include <atomic>
#include <cstdint>

#include <Driver/OniDriverAPI.h>

#include "platform/kinect/raw_depth.h"
#include "platform/onidriver/depth_stream.h"

namespace depthcap::kinect {

class KinectDevice;

class KinectDepthStream : public onidriver::FixedModeDepthStream {
 public:
  KinectDepthStream(KinectDevice& device, const RawToMmTable& table, double focal_px);
  ~KinectDepthStream() override;

  OniStatus start() override;
  void stop() override;

  static OniVideoMode VideoMode();

  // One raw 640x480 frame from libfreenect's depth callback (event thread).
  void Deliver(const uint16_t* raw, uint32_t device_timestamp);

 private:
  uint64_t TimestampUs(uint32_t device_timestamp);

  KinectDevice& device_;
  const RawToMmTable& table_;
  std::atomic<bool> started_{false};
  // Event thread only (reset by start() before the thread runs).
  uint64_t frames_ = 0;
  uint32_t last_timestamp_ = 0;
  uint64_t ticks_ = 0;  // 60 MHz ticks since the first frame
};

}  // namespace depthcap::kinect
