// The depth stream both project OpenNI2 drivers have (the virtual camera's and the
// Kinect v1's): one video mode, DEPTH_1_MM at width x height and fps, no cropping,
// and a mirroring flag; frames sent whole.
//
// Properties: VIDEO_MODE (get; set only to the one mode), CROPPING (reported
// disabled; enabling refused), STRIDE, HORIZONTAL_FOV / VERTICAL_FOV (radians, from
// the focal lengths), MAX_VALUE / MIN_VALUE (mm), MIRRORING (get/set). A driver's
// stream adds properties of its own by overriding the three property calls and
// falling back to these.
//
// Thread-safety: OpenNI2 calls properties from its threads; the mirroring flag is
// atomic, so the delivering thread may read it at any time.
#pragma once

#include <atomic>
#include <cstdint>

#include <Driver/OniDriverAPI.h>

namespace depthcap::onidriver {

struct DepthStreamShape {
  int width = 0;  // pixels
  int height = 0;
  int fps = 0;
  double fx = 0;  // focal lengths, pixels (the fields of view)
  double fy = 0;
  int max_depth_mm = 0;  // MAX_VALUE
};

// DEPTH_1_MM at width x height and fps.
OniVideoMode DepthVideoMode(int width, int height, int fps);

class FixedModeDepthStream : public oni::driver::StreamBase {
 public:
  explicit FixedModeDepthStream(const DepthStreamShape& shape);

  OniStatus getProperty(int propertyId, void* data, int* size) override;
  OniStatus setProperty(int propertyId, const void* data, int size) override;
  OniBool isPropertySupported(int propertyId) override;
  int getRequiredFrameSize() override;

  const OniVideoMode& videoMode() const { return mode_; }

 protected:
  bool mirrored() const { return mirrored_.load(); }
  // Completes `frame` (acquired from getServices(), its pixels written): size, sensor,
  // mode, stride, no cropping, `timestamp_us` and `frame_index`; hands it to OpenNI2
  // and releases it.
  void PublishFrame(OniFrame* frame, uint64_t timestamp_us, int frame_index);

 private:
  const DepthStreamShape shape_;
  const OniVideoMode mode_;
  std::atomic<bool> mirrored_{false};
};

}  // namespace depthcap::onidriver
