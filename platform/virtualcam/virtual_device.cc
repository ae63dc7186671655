#include "platform/virtualcam/virtual_device.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "platform/onidriver/property_answer.h"

namespace depthcap::virtualcam {

using onidriver::AnswerProperty;

namespace {

constexpr OniVersion kDriverVersion{0, 1, 0, 0};
constexpr int kHardwareVersion = 1;

OniStatus AnswerString(const std::string& text, void* data, int* size) {
  if (data == nullptr || size == nullptr || *size <= static_cast<int>(text.size())) return ONI_STATUS_BAD_PARAMETER;
  std::memcpy(data, text.c_str(), text.size() + 1);
  *size = static_cast<int>(text.size() + 1);
  return ONI_STATUS_OK;
}

}  // namespace

VirtualDevice::VirtualDevice(std::string uri, std::unique_ptr<FrameProvider> provider, bool loop)
    : uri_(std::move(uri)), provider_(std::move(provider)), loop_(loop) {
  mode_.pixelFormat = ONI_PIXEL_FORMAT_DEPTH_1_MM;
  mode_.resolutionX = provider_->width();
  mode_.resolutionY = provider_->height();
  mode_.fps = static_cast<int>(std::lround(provider_->fps()));
  sensor_.sensorType = ONI_SENSOR_DEPTH;
  sensor_.numSupportedVideoModes = 1;
  sensor_.pSupportedVideoModes = &mode_;
}

VirtualDevice::~VirtualDevice() {
  for (auto& s : streams_) s->stop();
  streams_.clear();
}

OniStatus VirtualDevice::getSensorInfoList(OniSensorInfo** sensors, int* count) {
  *sensors = &sensor_;
  *count = 1;
  return ONI_STATUS_OK;
}

oni::driver::StreamBase* VirtualDevice::createStream(OniSensorType type) {
  if (type != ONI_SENSOR_DEPTH) return nullptr;
  streams_.push_back(std::make_unique<VirtualDepthStream>(*provider_, loop_));
  return streams_.back().get();
}

void VirtualDevice::destroyStream(oni::driver::StreamBase* stream) {
  const auto it = std::find_if(streams_.begin(), streams_.end(), [stream](const auto& s) { return s.get() == stream; });
  if (it == streams_.end()) return;
  (*it)->stop();
  streams_.erase(it);
}

OniBool VirtualDevice::isPropertySupported(int propertyId) {
  switch (propertyId) {
    case ONI_DEVICE_PROPERTY_SERIAL_NUMBER:
    case ONI_DEVICE_PROPERTY_DRIVER_VERSION:
    case ONI_DEVICE_PROPERTY_HARDWARE_VERSION:
    case ONI_DEVICE_PROPERTY_FIRMWARE_VERSION:
    case ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION: return TRUE;
    default: return FALSE;
  }
}

OniStatus VirtualDevice::getProperty(int propertyId, void* data, int* size) {
  switch (propertyId) {
    case ONI_DEVICE_PROPERTY_SERIAL_NUMBER:
      return AnswerString("virtual-" + std::to_string(std::hash<std::string>()(uri_) % 1000000007u), data, size);
    case ONI_DEVICE_PROPERTY_DRIVER_VERSION: return AnswerProperty(kDriverVersion, data, size);
    case ONI_DEVICE_PROPERTY_HARDWARE_VERSION: return AnswerProperty(kHardwareVersion, data, size);
    case ONI_DEVICE_PROPERTY_FIRMWARE_VERSION: return AnswerString("depthcap-virtual 0.1", data, size);
    case ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION: return AnswerProperty(ONI_IMAGE_REGISTRATION_OFF, data, size);
    default: return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus VirtualDevice::setProperty(int propertyId, const void* data, int size) {
  if (propertyId == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION && data != nullptr &&
      size == static_cast<int>(sizeof(OniImageRegistrationMode))) {
    OniImageRegistrationMode mode;
    std::memcpy(&mode, data, sizeof mode);
    return mode == ONI_IMAGE_REGISTRATION_OFF ? ONI_STATUS_OK : ONI_STATUS_NOT_SUPPORTED;
  }
  return ONI_STATUS_NOT_SUPPORTED;
}

}  // namespace depthcap::virtualcam
