// People made of boxes, as depth frames with exact ground truth, for tests and
// benchmarks that need no data files. Header-only; two models:
//   - BoxPerson + RenderBoxes: axis-aligned boxes in the camera frame, ray-cast into
//     an ideal Kinect v1 frame (no noise, no background) with the hit mask (the
//     projection tests and bench/descriptor_bench.cc);
//   - BoxPersonInRoom: boxes standing on the floor of a lib/synth room, rendered
//     with its camera, the room itself removed (the segmentation tests; the caller
//     links depthcap_synth).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/synth/room.h"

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
      {x - 200, x + 200, -100, 500, z, z + 250},                                                    // torso
      {x - 90, x + 90, 520, 750, z + 20, z + 200},                                                  // head
      {x - 180, x - 30, -950, -100, z + 30, z + 200},                                               // legs
      {x + 30, x + 180, -950, -100, z + 30, z + 200}, {x - 300, x - 210, 0, 480, z + 10, z + 110},  // arms at the sides
      {x + 210, x + 300, 0, 480, z + 10, z + 110},
  };
  if (forward_arm) b.push_back({x + 40, x + 140, 250, 370, z - 500, z});
  return b;
}

// Standing at (x_mm, z_mm) on the floor of `room` (its furniture left out), about
// 1.75 m tall, the right arm reaching 0.35 m toward the camera when `arm_forward`;
// rendered with `room`'s camera (lib/synth, noise-free), only the person non-zero.
inline DepthFrame BoxPersonInRoom(const RoomSpec& room, int width, int height, float x_mm, float z_mm,
                                  bool arm_forward) {
  RoomSpec with = room;
  with.boxes.clear();
  auto add = [&](float dx, float dz, float w, float d, float h, float up) {
    with.boxes.push_back(RoomBox{x_mm + dx, z_mm + dz, w, d, h, up});
  };
  // Parts at distinct depths (fronts: torso 120 mm before the centre, head 150, legs
  // 40, arms 50), so that no one plane explains most of the person.
  add(-100, 60, 140, 200, 850, 0);    // left leg
  add(100, 60, 140, 200, 850, 0);     // right leg
  add(0, 0, 420, 240, 600, 850);      // torso
  add(0, -50, 180, 200, 290, 1440);   // head (overlapping the torso: a neck)
  add(-255, 20, 110, 140, 600, 850);  // left arm, hanging (touching the torso)
  if (arm_forward)
    add(255, -250, 110, 500, 110, 1300);  // right arm, forward
  else
    add(255, 20, 110, 140, 600, 850);
  RoomSpec empty = room;
  empty.boxes.clear();
  const Intrinsics k = Intrinsics::KinectV1(width, height);
  DepthFrame person = RenderRoomIdeal(with, k, width, height);
  const DepthFrame bare = RenderRoomIdeal(empty, k, width, height);
  for (size_t i = 0; i < person.depth_mm.size(); ++i)
    if (person.depth_mm[i] == bare.depth_mm[i]) person.depth_mm[i] = 0;
  return person;
}

// The pixels with a depth reading: the exact person mask of a background-free frame.
inline Mask NonZero(const DepthFrame& f) {
  Mask m(f.width, f.height);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = f.depth_mm[i] != 0;
  return m;
}

}  // namespace depthcap::testing
