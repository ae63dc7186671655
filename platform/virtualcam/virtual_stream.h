// The virtual camera's depth stream, as an OpenNI2 driver stream.
//
// A live stream: start() begins a thread that delivers frame k (counting from 0
// since start) at start + k / fps on the steady clock, with timestamp k * 1e6 / fps
// microseconds and frameIndex k + 1 (as real devices count), pixel format
// DEPTH_1_MM. It loops over the provider's frames, or, with loop=0, stops delivering
// after the last one. If rendering is slower than the rate, frames come late but
// none is skipped and timestamps stay on the nominal grid.
//
// Properties: platform/onidriver/depth_stream.h's (the provider's size, rate and
// intrinsics; MAX_VALUE 10000 mm; MIRRORING flips columns), and NUMBER_OF_FRAMES
// (frames in one pass; 0 when looping, i.e. endless).
//
// Thread-safety: OpenNI2 calls properties and start/stop from its threads; the
// delivery thread reads the mirroring flag atomically. The provider must outlive the
// stream (the device owns both).
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <Driver/OniDriverAPI.h>

#include "platform/onidriver/depth_stream.h"
#include "platform/virtualcam/frame_provider.h"

namespace depthcap::virtualcam {

class VirtualDepthStream : public onidriver::FixedModeDepthStream {
 public:
  VirtualDepthStream(const FrameProvider& provider, bool loop);
  ~VirtualDepthStream() override;

  OniStatus start() override;
  void stop() override;

  OniStatus getProperty(int propertyId, void* data, int* pDataSize) override;
  OniBool isPropertySupported(int propertyId) override;

 private:
  void Deliver();
  bool SleepUntil(std::chrono::steady_clock::time_point when);  // false when stopping
  void SendFrame(uint64_t k);

  const FrameProvider& provider_;
  const bool loop_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace depthcap::virtualcam
