// A virtual camera device: one depth sensor playing a FrameProvider.
//
// Device properties: platform/onidriver/depth_device.h's (SERIAL_NUMBER "virtual-"
// and a hash of the URI, FIRMWARE_VERSION "depthcap-virtual 0.1"); no playback
// properties, so OpenNI2 treats it as a live camera.
// Owns its provider and its streams. Thread-safety: as OpenNI2 drives devices.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Driver/OniDriverAPI.h>

#include "platform/onidriver/depth_device.h"
#include "platform/virtualcam/frame_provider.h"
#include "platform/virtualcam/virtual_stream.h"

namespace depthcap::virtualcam {

class VirtualDevice : public onidriver::DepthDevice {
 public:
  VirtualDevice(const std::string& uri, std::unique_ptr<FrameProvider> provider, bool loop);
  ~VirtualDevice() override;

  oni::driver::StreamBase* createStream(OniSensorType type) override;
  void destroyStream(oni::driver::StreamBase* stream) override;

 private:
  std::unique_ptr<FrameProvider> provider_;
  bool loop_;
  std::vector<std::unique_ptr<VirtualDepthStream>> streams_;
};

}  // namespace depthcap::virtualcam
