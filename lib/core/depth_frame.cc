#include "lib/core/depth_frame.h"

#include <utility>

namespace depthcap {

Intrinsics Intrinsics::KinectV1(int width, int height) {
  // Fitted on MSR Action3D at 320x240: f = 285 px, principal point (160, 121); other
  // resolutions scale it (570 px at 640x480, within 0.2% of the commonly quoted 571).
  const double sx = width / 320.0;
  const double sy = height / 240.0;
  Intrinsics k;
  k.fx = 285.0 * sx;
  k.fy = 285.0 * sy;
  k.cx = 160.0 * sx;
  k.cy = 121.0 * sy;
  return k;
}

namespace {

void HalveInto(const DepthFrame& in, DepthFrame* out) {
  out->width = in.width / 2;
  out->height = in.height / 2;
  out->capture_time_us = in.capture_time_us;
  out->frame_number = in.frame_number;
  out->intrinsics = {in.intrinsics.fx / 2, in.intrinsics.fy / 2, in.intrinsics.cx / 2, in.intrinsics.cy / 2};
  out->depth_mm.resize(static_cast<size_t>(out->width) * static_cast<size_t>(out->height));
  uint16_t* dst = out->depth_mm.data();
  for (int v = 0; v < out->height; ++v) {
    const uint16_t* src = &in.depth_mm[in.index(0, 2 * v)];
    for (int u = 0; u < out->width; ++u) *dst++ = src[2 * u];
  }
}

}  // namespace

DepthFrame HalveResolution(const DepthFrame& frame) {
  DepthFrame out;
  HalveInto(frame, &out);
  return out;
}

const DepthFrame& AtWorkingResolution(const DepthFrame& frame, DepthFrame* scratch) {
  const bool well_formed =
      !frame.empty() && frame.depth_mm.size() == static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height);
  if (!well_formed || frame.width <= kWorkingWidth || frame.height < 2) return frame;  // stages name what is wrong
  HalveInto(frame, scratch);
  while (scratch->width > kWorkingWidth && scratch->height >= 2) {
    DepthFrame again;
    HalveInto(*scratch, &again);
    *scratch = std::move(again);
  }
  return *scratch;
}

}  // namespace depthcap
