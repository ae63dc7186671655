// A person made of boxes, as a background-free depth frame (only the person's pixels
// are non-zero), for tests that need exact ground truth without the real data.
#pragma once

#include "lib/core/depth_frame.h"
#include "lib/synth/room.h"

namespace depthcap::testing {

// Standing at (x_mm, z_mm) on the floor, about 1.75 m tall, the right arm reaching
// 0.35 m toward the camera when `arm_forward`. Rendered with `room`'s camera.
inline DepthFrame BoxPerson(const RoomSpec& room, int width, int height, float x_mm, float z_mm,
                            bool arm_forward) {
  RoomSpec with = room;
  with.boxes.clear();
  auto add = [&](float dx, float dz, float w, float d, float h, float up) {
    with.boxes.push_back(RoomBox{x_mm + dx, z_mm + dz, w, d, h, up});
  };
  // Parts at distinct depths (fronts: torso 120 mm before the centre, head 150, legs
  // 40, arms 50), so that no one plane explains most of the person.
  add(-100, 60, 140, 200, 850, 0);     // left leg
  add(100, 60, 140, 200, 850, 0);      // right leg
  add(0, 0, 420, 240, 600, 850);       // torso
  add(0, -50, 180, 200, 290, 1440);    // head (overlapping the torso: a neck)
  add(-255, 20, 110, 140, 600, 850);   // left arm, hanging (touching the torso)
  if (arm_forward) add(255, -250, 110, 500, 110, 1300);  // right arm, forward
  else add(255, 20, 110, 140, 600, 850);
  RoomSpec empty = room;
  empty.boxes.clear();
  const Intrinsics k = Intrinsics::KinectV1(width, height);
  DepthFrame person = RenderRoomIdeal(with, k, width, height);
  const DepthFrame bare = RenderRoomIdeal(empty, k, width, height);
  for (size_t i = 0; i < person.depth_mm.size(); ++i)
    if (person.depth_mm[i] == bare.depth_mm[i]) person.depth_mm[i] = 0;
  return person;
}

inline Mask NonZero(const DepthFrame& f) {
  Mask m(f.width, f.height);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = f.depth_mm[i] != 0;
  return m;
}

}  // namespace depthcap::testing
