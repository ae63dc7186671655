#include "platform/onidriver/depth_device.h"

#include <cstring>
#include <utility>

#include "platform/onidriver/property_answer.h"

namespace depthcap::onidriver {
namespace {

constexpr OniVersion kDriverVersion{0, 1, 0, 0};
constexpr int kHardwareVersion = 1;

}  // namespace

DepthDevice::DepthDevice(const OniVideoMode& mode, std::string serial, std::string firmware)
    : serial_(std::move(serial)), firmware_(std::move(firmware)), mode_(mode) {
  sensor_.sensorType = ONI_SENSOR_DEPTH;
  sensor_.numSupportedVideoModes = 1;
  sensor_.pSupportedVideoModes = &mode_;
}

OniStatus DepthDevice::getSensorInfoList(OniSensorInfo** sensors, int* count) {
  *sensors = &sensor_;
  *count = 1;
  return ONI_STATUS_OK;
}

OniBool DepthDevice::isPropertySupported(int propertyId) {
  switch (propertyId) {
    case ONI_DEVICE_PROPERTY_SERIAL_NUMBER:
    case ONI_DEVICE_PROPERTY_DRIVER_VERSION:
    case ONI_DEVICE_PROPERTY_HARDWARE_VERSION:
    case ONI_DEVICE_PROPERTY_FIRMWARE_VERSION:
    case ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION: return TRUE;
    default: return FALSE;
  }
}

OniStatus DepthDevice::getProperty(int propertyId, void* data, int* size) {
  switch (propertyId) {
    case ONI_DEVICE_PROPERTY_SERIAL_NUMBER: return AnswerString(serial_, data, size);
    case ONI_DEVICE_PROPERTY_DRIVER_VERSION: return AnswerProperty(kDriverVersion, data, size);
    case ONI_DEVICE_PROPERTY_HARDWARE_VERSION: return AnswerProperty(kHardwareVersion, data, size);
    case ONI_DEVICE_PROPERTY_FIRMWARE_VERSION: return AnswerString(firmware_, data, size);
    case ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION: return AnswerProperty(ONI_IMAGE_REGISTRATION_OFF, data, size);
    default: return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus DepthDevice::setProperty(int propertyId, const void* data, int size) {
  if (propertyId == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION && data != nullptr &&
      size == static_cast<int>(sizeof(OniImageRegistrationMode))) {
    OniImageRegistrationMode mode;
    std::memcpy(&mode, data, sizeof mode);
    return mode == ONI_IMAGE_REGISTRATION_OFF ? ONI_STATUS_OK : ONI_STATUS_NOT_SUPPORTED;
  }
  return ONI_STATUS_NOT_SUPPORTED;
}

}  // namespace depthcap::onidriver
