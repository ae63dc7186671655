// One Kinect v1 opened through libfreenect's C API, as an OpenNI2 driver device.
//
// Each device has a libfreenect context of its own with only the camera subdevice,
// 11-bit depth at 640x480 (the one format fakenect replays) and the device's raw ->
// mm table (its zero-plane parameters from freenect_copy_registration where the
// library has it, the nominal ones under fakenect).
//
// While the depth stream runs, an event thread calls freenect_process_events_timeout
// (100 ms); libfreenect calls the depth callback from there. An error from it (a
// vanished device; fakenect at the end of its dump) is a lost camera: the thread
// ends with a line on stderr, no more frames come (the application's wait for one
// times out), and the device cannot be started again: the application closes it
// and opens the URI anew. Never an abort.
//
// Device properties: platform/onidriver/depth_device.h's, as the virtual camera's
// (SERIAL_NUMBER: the Kinect's serial, its URI where unknown; FIRMWARE_VERSION "depthcap-kinect 0.1
// (libfreenect)").
// Thread-safety: as OpenNI2 drives devices; one depth stream per device.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <Driver/OniDriverAPI.h>
#include <libfreenect.h>

#include "lib/core/status.h"
#include "platform/kinect/kinect_stream.h"
#include "platform/kinect/raw_depth.h"
#include "platform/onidriver/depth_device.h"

namespace depthcap::kinect {

class KinectDevice : public onidriver::DepthDevice {
 public:
  // Opens device `index`. NotFound when libfreenect cannot open it, IOError when
  // libfreenect does not start.
  static Result<std::unique_ptr<KinectDevice>> Open(int index, std::string serial);
  ~KinectDevice() override;

  oni::driver::StreamBase* createStream(OniSensorType type) override;
  void destroyStream(oni::driver::StreamBase* stream) override;

  const DepthParameters& parameters() const { return parameters_; }

  // From the stream: start libfreenect's depth and the event thread / stop both.
  Status StartDepth(KinectDepthStream* stream);
  void StopDepth();

 private:
  explicit KinectDevice(std::string serial);
  void ReadParameters();
  void EventLoop();
  static void OnDepth(freenect_device* dev, void* data, uint32_t timestamp);

  std::string uri_;  // freenect://N
  freenect_context* context_ = nullptr;
  freenect_device* device_ = nullptr;
  DepthParameters parameters_ = DepthParameters::Nominal();
  RawToMmTable table_{};
  std::unique_ptr<KinectDepthStream> stream_;
  std::mutex mutex_;  // StartDepth / StopDepth
  std::atomic<KinectDepthStream*> delivering_{nullptr};
  std::atomic<bool> stopping_{false};
  std::atomic<bool> lost_{false};
  std::thread events_;
};

}  // namespace depthcap::kinect
