#include "lib/core/depth_frame.h"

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

}  // namespace depthcap
