#include "platform/onidriver/depth_stream.h"

#include <cmath>

#include "platform/onidriver/property_answer.h"

namespace depthcap::onidriver {
namespace {

float FieldOfView(int pixels, double focal_px) {
  return static_cast<float>(2.0 * std::atan(0.5 * static_cast<double>(pixels) / focal_px));
}

}  // namespace

OniVideoMode DepthVideoMode(int width, int height, int fps) {
  OniVideoMode mode{};
  mode.pixelFormat = ONI_PIXEL_FORMAT_DEPTH_1_MM;
  mode.resolutionX = width;
  mode.resolutionY = height;
  mode.fps = fps;
  return mode;
}

FixedModeDepthStream::FixedModeDepthStream(const DepthStreamShape& shape)
    : shape_(shape), mode_(DepthVideoMode(shape.width, shape.height, shape.fps)) {}

int FixedModeDepthStream::getRequiredFrameSize() {
  return shape_.width * shape_.height * static_cast<int>(sizeof(OniDepthPixel));
}

void FixedModeDepthStream::PublishFrame(OniFrame* frame, uint64_t timestamp_us, int frame_index) {
  frame->dataSize = getRequiredFrameSize();
  frame->sensorType = ONI_SENSOR_DEPTH;
  frame->timestamp = timestamp_us;
  frame->frameIndex = frame_index;
  frame->width = shape_.width;
  frame->height = shape_.height;
  frame->videoMode = mode_;
  frame->croppingEnabled = FALSE;
  frame->cropOriginX = 0;
  frame->cropOriginY = 0;
  frame->stride = shape_.width * static_cast<int>(sizeof(OniDepthPixel));
  raiseNewFrame(frame);
  getServices().releaseFrame(frame);
}

OniBool FixedModeDepthStream::isPropertySupported(int propertyId) {
  switch (propertyId) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
    case ONI_STREAM_PROPERTY_CROPPING:
    case ONI_STREAM_PROPERTY_STRIDE:
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
    case ONI_STREAM_PROPERTY_MAX_VALUE:
    case ONI_STREAM_PROPERTY_MIN_VALUE:
    case ONI_STREAM_PROPERTY_MIRRORING: return TRUE;
    default: return FALSE;
  }
}

OniStatus FixedModeDepthStream::getProperty(int propertyId, void* data, int* size) {
  switch (propertyId) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE: return AnswerProperty(mode_, data, size);
    case ONI_STREAM_PROPERTY_CROPPING:
      return AnswerProperty(OniCropping{FALSE, 0, 0, shape_.width, shape_.height}, data, size);
    case ONI_STREAM_PROPERTY_STRIDE:
      return AnswerProperty(shape_.width * static_cast<int>(sizeof(OniDepthPixel)), data, size);
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV: return AnswerProperty(FieldOfView(shape_.width, shape_.fx), data, size);
    case ONI_STREAM_PROPERTY_VERTICAL_FOV: return AnswerProperty(FieldOfView(shape_.height, shape_.fy), data, size);
    case ONI_STREAM_PROPERTY_MAX_VALUE: return AnswerProperty(shape_.max_depth_mm, data, size);
    case ONI_STREAM_PROPERTY_MIN_VALUE: return AnswerProperty(0, data, size);
    case ONI_STREAM_PROPERTY_MIRRORING: return AnswerProperty(OniBool{mirrored() ? TRUE : FALSE}, data, size);
    default: return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus FixedModeDepthStream::setProperty(int propertyId, const void* data, int size) {
  return SetFixedModeProperty(propertyId, data, size, mode_, isPropertySupported(propertyId), &mirrored_);
}

}  // namespace depthcap::onidriver
