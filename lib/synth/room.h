// Generated rooms as a Kinect v1-like depth camera sees them, and a compositor that
// puts a real person (the non-zero pixels of a background-free frame, e.g. MSR
// Action3D) into one with z-buffering. Everything is deterministic given the seed.
//
// World frame (mm): the floor is Y = 0, Y up; the camera sits at (0, camera_height, 0)
// looking along +Z, pitched down by camera_pitch_deg; X to the camera's right. The
// camera frame is the project's (lib/core/depth_frame.h).
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"

namespace depthcap {

// An axis-aligned box standing on (or floating above) the floor, world frame, mm.
struct RoomBox {
  float center_x_mm = 0;
  float center_z_mm = 2000;  // centre of the footprint
  float width_mm = 500;      // along X
  float depth_mm = 500;      // along Z
  float height_mm = 800;     // along Y
  float elevation_mm = 0;    // bottom above the floor
};

// What the sensor does to the ideal depth (Kinect v1, structured light).
struct SensorModel {
  double noise_per_m2_mm = 1.5;        // sigma = this * (Z / 1 m)^2 (Khoshelham & Elberink)
  double disparity_constant = 348000;  // quantisation: Z = C / round(C / Z); 0 = none
  double baseline_mm = 75;             // projector offset: shadows left of near objects
  bool projector_shadows = true;
  double edge_dropout_rate = 0.3;  // far-side pixels at depth edges (> 5% jump)
  double dropout_rate = 0.002;     // random single-pixel dropouts
  uint16_t min_range_mm = 500;     // readings outside [min, max] become 0
  uint16_t max_range_mm = 6000;
};

struct RoomSpec {
  double camera_height_mm = 1000;
  double camera_pitch_deg = 0;  // positive = looking down
  double back_wall_mm = 4000;   // the wall Z = back_wall_mm (world)
  std::vector<RoomBox> boxes;
  SensorModel sensor;
};

// The room's exact depth (no noise, holes or quantisation); 0 where a ray hits nothing.
DepthFrame RenderRoomIdeal(const RoomSpec& room, const Intrinsics& k, int width, int height);

// Applies shadows, edge and random dropouts, then noise and quantisation. Pixels set
// in `measured` (may be null) are real readings already: they may be dropped but get
// no noise or quantisation.
void ApplySensorModel(DepthFrame& frame, const SensorModel& sensor, uint32_t seed, const Mask* measured);

// RenderRoomIdeal + ApplySensorModel.
DepthFrame RenderRoom(const RoomSpec& room, const Intrinsics& k, int width, int height, uint32_t seed);

// A room with furniture around a person standing at (person_x_mm, person_z_mm) on the
// floor (world): 1-2 low boxes (0.3-0.65 m) 0.6-1.3 m nearer than the person and off
// to a side (they may hide part of a leg), 1-2 boxes (0.4-1.2 m tall) within 0.3 m of
// the person's depth beside them (0.7-1.4 m from the person's centre to the box's
// edge), 1-3 boxes (0.4-1.8 m) at least 0.7 m behind; back wall 3-4.5 m but at
// least 1 m behind the person; camera 0.7-1.3 m high (CompositePerson overrides
// it), pitched down 0-8 degrees.
RoomSpec RandomRoom(uint32_t seed, double person_x_mm, double person_z_mm);

// A camera-frame point (mm) in the world frame of `room`.
Point3 CameraToWorld(const RoomSpec& room, const Point3& p);

struct Composite {
  DepthFrame frame;  // the room with the person, after the sensor model
  Mask truth;        // person pixels that won the z-test (before any dropout)
  RoomSpec room;     // the room as used (camera height set under the person's feet)
};

// Puts the non-zero pixels of `person` into a room: the camera height is chosen so
// that the floor passes through the person's lowest points (0.5th percentile of
// height), then a room is drawn by RandomRoom(seed, ...) unless `room` is given
// (its camera height is overridden), z-buffered, and the sensor model applied.
// REQUIRES: person has at least one non-zero pixel.
Composite CompositePerson(const DepthFrame& person, uint32_t seed, const RoomSpec* room = nullptr);

}  // namespace depthcap
