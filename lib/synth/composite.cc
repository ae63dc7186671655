#include "lib/synth/people.h"
#include "lib/synth/room.h"

namespace depthcap {

Composite CompositePerson(const DepthFrame& person, uint32_t seed, const RoomSpec* room) {
  Composite c;
  c.room = room ? *room : RandomRoom(seed, 0, 0);
  RoomSpec at_zero = c.room;  // where the person stands with the camera at height 0
  at_zero.camera_height_mm = 0;
  const FloorSpot first = PersonFloorSpot(person, at_zero);
  if (!room) {  // furniture around where the person stands (pitch is already drawn)
    const double pitch = c.room.camera_pitch_deg;
    c.room = RandomRoom(seed, first.x_mm, first.z_mm);
    c.room.camera_pitch_deg = pitch;
  }
  c.room.camera_height_mm = -first.lowest_mm;
  c.frame = RenderRoomIdeal(c.room, person.intrinsics, person.width, person.height);
  c.frame.frame_number = person.frame_number;
  c.frame.capture_time_us = person.capture_time_us;
  c.truth = Mask(person.width, person.height);
  Mask measured(person.width, person.height);
  for (size_t i = 0; i < person.depth_mm.size(); ++i) {
    const uint16_t p = person.depth_mm[i];
    uint16_t& z = c.frame.depth_mm[i];
    if (p == 0 || (z != 0 && z <= p)) continue;
    z = p;
    c.truth.data[i] = 1;
    measured.data[i] = 1;
  }
  ApplySensorModel(c.frame, c.room.sensor, seed, &measured);
  return c;
}

}  // namespace depthcap
