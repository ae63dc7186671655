// The device both project OpenNI2 drivers have: one depth sensor with one video mode.
//
// Device properties: SERIAL_NUMBER and FIRMWARE_VERSION (strings, the driver's),
// DRIVER_VERSION (OniVersion 0.1.0.0), HARDWARE_VERSION (int, 1), IMAGE_REGISTRATION
// (get: OFF; set: OFF only). No playback properties, so OpenNI2 treats the device as
// a live camera. A driver's device adds its streams (createStream, destroyStream).
// Thread-safety: as OpenNI2 drives devices; the answers never change.
#pragma once

#include <string>

#include <Driver/OniDriverAPI.h>

namespace depthcap::onidriver {

class DepthDevice : public oni::driver::DeviceBase {
 public:
  DepthDevice(const OniVideoMode& mode, std::string serial, std::string firmware);
  DepthDevice(const DepthDevice&) = delete;
  DepthDevice& operator=(const DepthDevice&) = delete;

  OniStatus getSensorInfoList(OniSensorInfo** sensors, int* count) override;

  OniStatus getProperty(int propertyId, void* data, int* size) override;
  OniStatus setProperty(int propertyId, const void* data, int size) override;
  OniBool isPropertySupported(int propertyId) override;

  const std::string& serial() const { return serial_; }

 private:
  const std::string serial_;
  const std::string firmware_;
  OniVideoMode mode_;
  OniSensorInfo sensor_{};
};

}  // namespace depthcap::onidriver
