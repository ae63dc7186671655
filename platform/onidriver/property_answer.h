// Answering OpenNI2 property queries from the driver side (shared by the project's
// OpenNI2 drivers: the virtual camera and the Kinect v1; depth_stream.h and
// depth_device.h answer with these).
#pragma once

#include <atomic>
#include <cstring>
#include <string>

#include <OniCProperties.h>
#include <OniCTypes.h>

namespace depthcap::onidriver {

// Copies `value` into an OpenNI2 property buffer of at least its size and sets *size
// to the size written (the Recorder asks with a larger generic buffer).
template <typename T>
OniStatus AnswerProperty(const T& value, void* data, int* size) {
  if (data == nullptr || size == nullptr || *size < static_cast<int>(sizeof(T))) return ONI_STATUS_BAD_PARAMETER;
  std::memcpy(data, &value, sizeof(T));
  *size = static_cast<int>(sizeof(T));
  return ONI_STATUS_OK;
}

// Copies `text` and its terminating NUL into an OpenNI2 property buffer larger than
// the text and sets *size to the bytes written.
inline OniStatus AnswerString(const std::string& text, void* data, int* size) {
  if (data == nullptr || size == nullptr || *size <= static_cast<int>(text.size())) return ONI_STATUS_BAD_PARAMETER;
  std::memcpy(data, text.c_str(), text.size() + 1);
  *size = static_cast<int>(text.size() + 1);
  return ONI_STATUS_OK;
}

// setProperty for a depth stream with one fixed video mode, no cropping and a
// mirroring flag (both project drivers' streams): the same video mode or cropping
// off is ONI_STATUS_OK, another mode or cropping on ONI_STATUS_NOT_SUPPORTED;
// mirroring is stored in *mirrored. A null `data`, or a `supported` property of the
// wrong size, is ONI_STATUS_BAD_PARAMETER; anything else ONI_STATUS_NOT_SUPPORTED.
inline OniStatus SetFixedModeProperty(int property, const void* data, int size, const OniVideoMode& mode,
                                      bool supported, std::atomic<bool>* mirrored) {
  if (data == nullptr) return ONI_STATUS_BAD_PARAMETER;
  if (property == ONI_STREAM_PROPERTY_VIDEO_MODE && size == static_cast<int>(sizeof(OniVideoMode))) {
    OniVideoMode wanted;
    std::memcpy(&wanted, data, sizeof wanted);
    const bool same = wanted.pixelFormat == mode.pixelFormat && wanted.resolutionX == mode.resolutionX &&
                      wanted.resolutionY == mode.resolutionY && wanted.fps == mode.fps;
    return same ? ONI_STATUS_OK : ONI_STATUS_NOT_SUPPORTED;
  }
  if (property == ONI_STREAM_PROPERTY_CROPPING && size == static_cast<int>(sizeof(OniCropping))) {
    OniCropping wanted;
    std::memcpy(&wanted, data, sizeof wanted);
    return wanted.enabled ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_OK;
  }
  if (property == ONI_STREAM_PROPERTY_MIRRORING && size == static_cast<int>(sizeof(OniBool))) {
    OniBool on;
    std::memcpy(&on, data, sizeof on);
    mirrored->store(on != FALSE);
    return ONI_STATUS_OK;
  }
  return supported ? ONI_STATUS_BAD_PARAMETER : ONI_STATUS_NOT_SUPPORTED;
}

}  // namespace depthcap::onidriver
