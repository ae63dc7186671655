#include <algorithm>
#include <cassert>
#include <vector>

#include "lib/synth/room.h"

namespace depthcap {
namespace {

struct PersonPlacement {
  double lowest_height_mm = 0;  // of the person's points, relative to the camera height
  double x_mm = 0, z_mm = 0;    // median position on the floor, world
};

// Where the person stands in a room with the given pitch and camera height 0.
PersonPlacement Place(const DepthFrame& person, const RoomSpec& room) {
  RoomSpec at_zero = room;
  at_zero.camera_height_mm = 0;
  std::vector<float> heights, xs, zs;
  for (int v = 0; v < person.height; ++v) {
    for (int u = 0; u < person.width; ++u) {
      const uint16_t z = person.at(u, v);
      if (z == 0) continue;
      const Point3 w =
          CameraToWorld(at_zero, Unproject(person.intrinsics, static_cast<float>(u), static_cast<float>(v), z));
      heights.push_back(w.y), xs.push_back(w.x), zs.push_back(w.z);
    }
  }
  assert(!heights.empty());
  auto quantile = [](std::vector<float>& x, double q) {
    const size_t i = static_cast<size_t>(q * static_cast<double>(x.size() - 1));
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(i), x.end());
    return static_cast<double>(x[i]);
  };
  return {quantile(heights, 0.005), quantile(xs, 0.5), quantile(zs, 0.5)};
}

}  // namespace

Composite CompositePerson(const DepthFrame& person, uint32_t seed, const RoomSpec* room) {
  Composite c;
  c.room = room ? *room : RandomRoom(seed, 0, 0);
  const PersonPlacement first = Place(person, c.room);
  if (!room) {  // furniture around where the person stands (pitch is already drawn)
    const double pitch = c.room.camera_pitch_deg;
    c.room = RandomRoom(seed, first.x_mm, first.z_mm);
    c.room.camera_pitch_deg = pitch;
  }
  c.room.camera_height_mm = -first.lowest_height_mm;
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
