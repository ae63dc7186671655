// Answering OpenNI2 property queries from the driver side (shared by the project's
// OpenNI2 drivers: the virtual camera and the Kinect v1).
#pragma once

#include <cstring>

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

}  // namespace depthcap::onidriver
