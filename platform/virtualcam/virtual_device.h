// A virtual camera device: one depth sensor playing a FrameProvider.
//
// Device properties: SERIAL_NUMBER (string, the URI's hash), DRIVER_VERSION
// (OniVersion), HARDWARE_VERSION (int), FIRMWARE_VERSION (string), IMAGE_REGISTRATION
// (OFF only). No playback properties, so OpenNI2 treats it as a live camera.
// Owns its provider and its streams. Thread-safety: as OpenNI2 drives devices.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Driver/OniDriverAPI.h>

#include "platform/virtualcam/frame_provider.h"
#include "platform/virtualcam/virtual_stream.h"

namespace depthcap::virtualcam {

class VirtualDevice : public oni::driver::DeviceBase {
 public:
  VirtualDevice(std::string uri, std::unique_ptr<FrameProvider> provider, bool loop);
  ~VirtualDevice() override;

  OniStatus getSensorInfoList(OniSensorInfo** sensors, int* count) override;
  oni::driver::StreamBase* createStream(OniSensorType type) override;
  void destroyStream(oni::driver::StreamBase* stream) override;

  OniStatus getProperty(int propertyId, void* data, int* pDataSize) override;
  OniStatus setProperty(int propertyId, const void* data, int dataSize) override;
  OniBool isPropertySupported(int propertyId) override;

 private:
  std::string uri_;
  std::unique_ptr<FrameProvider> provider_;
  bool loop_;
  OniVideoMode mode_{};
  OniSensorInfo sensor_{};
  std::vector<std::unique_ptr<VirtualDepthStream>> streams_;
};

}  // namespace depthcap::virtualcam
