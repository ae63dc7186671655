// A person made of axis-aligned boxes, ray-cast into a Kinect v1 depth frame (ideal:
// no noise, no background), for the projection tests and benchmark. Header-only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"

namespace depthcap::testing {

struct Box {  // camera frame, mm (X right, Y up, Z away)
  double x0, x1, y0, y1, z0, z1;
};

struct BoxScene {
  DepthFrame frame;
  Mask mask;  // pixels where a box was hit
};

// Distance along the ray (dx, dy, 1) to its first hit of `b`, or a negative number.
inline double RayHit(const Box& b, double dx, double dy) {
  double enter = 0, leave = 1e9;
  const double origin_dir[3][3] = {{dx, b.x0, b.x1}, {dy, b.y0, b.y1}, {1.0, b.z0, b.z1}};
  for (const auto& axis : origin_dir) {
    if (axis[0] == 0) {
      if (axis[1] > 0 || axis[2] < 0) return -1;
      continue;
    }
    const double t0 = axis[1] / axis[0], t1 = axis[2] / axis[0];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  return enter <= leave ? enter : -1;
}

inline BoxScene RenderBoxes(const std::vector<Box>& boxes, int width = 320, int height = 240) {
  BoxScene s{DepthFrame(width, height, Intrinsics::KinectV1(width, height)), Mask(width, height)};
  const Intrinsics& k = s.frame.intrinsics;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double nearest = 1e9;
      for (const Box& b : boxes) {
        const double t = RayHit(b, (u - k.cx) / k.fx, (v - k.cy) / k.fy * -1.0);
        if (t > 0) nearest = std::min(nearest, t);
      }
      if (nearest > 65535) continue;
      s.frame.at(u, v) = static_cast<uint16_t>(std::lround(nearest));
      s.mask.at(u, v) = 1;
    }
  }
  return s;
}

// A standing person, 1700 mm tall, front of the torso at depth `z` and centred on X =
// `x`, hips at Y = 0: torso, head, two legs, arms hanging at the sides. With
// `forward_arm`, a block (a fist and forearm) at shoulder height reaches 500 mm toward
// the camera from the chest, inside the torso's front outline when x = 0.
inline std::vector<Box> BoxPerson(double x, double z, bool forward_arm) {
  std::vector<Box> b = {
      {x - 200, x + 200, -100, 500, z, z + 250},        // torso
      {x - 90, x + 90, 520, 750, z + 20, z + 200},      // head
      {x - 180, x - 30, -950, -100, z + 30, z + 200},   // legs
      {x + 30, x + 180, -950, -100, z + 30, z + 200},
      {x - 300, x - 210, 0, 480, z + 10, z + 110},      // arms at the sides
      {x + 210, x + 300, 0, 480, z + 10, z + 110},
  };
  if (forward_arm) b.push_back({x + 40, x + 140, 250, 370, z - 500, z});
  return b;
}

}  // namespace depthcap::testing
