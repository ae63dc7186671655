// Several real people in one generated room: each person (the non-zero pixels of a
// background-free frame, e.g. MSR Action3D) is moved by a rigid translation along the
// room's floor, its pixels re-projected at the new position and depth, z-buffered
// against the other people and the room, and the sensor model applied once to the
// whole frame. Each person's ground-truth skeleton is moved by the same translation.
// Everything is deterministic given the inputs and the seed.
//
// World and camera frames as in room.h. Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/synth/room.h"

namespace depthcap {

// Where a person stands in `room` (its camera height and pitch), world frame, mm:
// the height of their lowest points (0.5th percentile, as CompositePerson) and the
// median floor position of their pixels. REQUIRES: person has a non-zero pixel.
struct FloorSpot {
  double lowest_mm = 0;
  double x_mm = 0, z_mm = 0;
};
FloorSpot PersonFloorSpot(const DepthFrame& person, const RoomSpec& room);

// The world translation that takes a person standing at `from` to the floor position
// (x_mm, z_mm) with their lowest points on the floor (Y = 0).
Point3 FloorMove(const FloorSpot& from, double x_mm, double z_mm);

// A world-frame translation as a camera-frame translation in `room` (pitch only: a
// vector, so the camera height does not enter).
Point3 WorldToCameraVector(const RoomSpec& room, const Point3& v);

// One person to put into a room.
struct PersonPlacement {
  const DepthFrame* depth = nullptr;  // background-free; non-zero = the person
  const Skeleton* truth = nullptr;    // the person's ground truth in depth's camera, or null
  Point3 move_world_mm;               // the translation (FloorMove)
};

struct PeopleComposite {
  DepthFrame frame;                 // the room with every person, after the sensor model
  std::vector<Mask> truth;          // per person: their pixels that won the z-test (before dropouts)
  std::vector<Skeleton> skeletons;  // per person: the truth moved (joints with confidence 0 stay
                                    // as they are); a default Skeleton when truth was null
};

// The joints of `truth` moved by the camera-frame translation `move_camera_mm`, their
// pixels re-projected with `k`; joints with confidence 0 are left as they are.
Skeleton MoveSkeleton(const Skeleton& truth, const Point3& move_camera_mm, const Intrinsics& k);

// Renders `room` (ideal), then each person in order: every pixel is unprojected,
// translated, and splatted over the target pixels its footprint covers (pixel centres
// within the re-projected pixel's extent, so a person moved nearer has no holes),
// keeping the nearest reading per pixel against the room and the people before it.
// Then ApplySensorModel(room.sensor, seed) with every person's pixels as measured.
// The frame takes the first person's intrinsics, size, frame number and time.
// REQUIRES: at least one person; every depth the same size and intrinsics.
PeopleComposite CompositePeople(std::span<const PersonPlacement> people, const RoomSpec& room, uint32_t seed);

// A floor position, world frame, mm.
struct FloorPosition {
  double x_mm = 0, z_mm = 0;
};

// A room for people standing at the given floor positions: RandomRoom(seed, ...)
// around their mean position, without the boxes whose footprint, grown by
// `clearance_mm`, holds any of the positions, and with the back wall at least 1 m
// behind the farthest. REQUIRES: at least one position.
RoomSpec RoomForPeople(uint32_t seed, std::span<const FloorPosition> positions, double clearance_mm = 450);

}  // namespace depthcap
