// The generated rooms: geometry, determinism and the sensor model's properties.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "lib/synth/room.h"
#include "tests/support/box_person.h"

namespace depthcap {
namespace {

RoomSpec WallOnly(double wall_mm) {
  RoomSpec room;
  room.camera_height_mm = 1e6;  // the floor lies far below every ray that reaches the wall
  room.camera_pitch_deg = 0;
  room.back_wall_mm = wall_mm;
  return room;
}

struct WallStats {
  double mean_error_mm = 0;  // mean depth - wall
  double std_mm = 0;         // around the wall
};

// Depth statistics around a wall `wall_mm` away over the central 160x120 pixels (a
// wall facing the camera: the pixels' depths are all exactly wall_mm before noise).
WallStats WallNoise(double wall_mm, uint32_t seed) {
  RoomSpec room = WallOnly(wall_mm);
  room.sensor.disparity_constant = 0;
  room.sensor.dropout_rate = 0;
  const DepthFrame f = RenderRoom(room, Intrinsics::KinectV1(320, 240), 320, 240, seed);
  double s1 = 0, s2 = 0, n = 0;
  for (int v = 60; v < 180; ++v)
    for (int u = 80; u < 240; ++u) {
      const double d = f.at(u, v) - wall_mm;
      s1 += d, s2 += d * d, n += 1;
    }
  return {s1 / n, std::sqrt(s2 / n)};
}

// FNV-1a over a frame's depths.
uint64_t Checksum(const DepthFrame& f) {
  uint64_t h = 1469598103934665603ull;
  for (uint16_t z : f.depth_mm) {
    h = (h ^ (z & 0xFFu)) * 1099511628211ull;
    h = (h ^ (z >> 8)) * 1099511628211ull;
  }
  return h;
}

TEST_CASE("RenderRoomIdeal puts the wall and the floor where the geometry says", "[synth]") {
  RoomSpec room;
  room.camera_height_mm = 1000;
  room.camera_pitch_deg = 0;
  room.back_wall_mm = 4000;
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  const DepthFrame f = RenderRoomIdeal(room, k, 320, 240);
  CHECK(f.at(160, 121) == 4000);  // the optical axis meets the wall
  // The bottom row sees the floor at Z = height * fy / (v - cy).
  CHECK(f.at(160, 239) == Approx(1000.0 * 285.0 / (239 - 121)).margin(1));
}

TEST_CASE("RenderRoom is deterministic in its seed", "[synth]") {
  const RoomSpec room = RandomRoom(5, 0, 2500);
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  const DepthFrame a = RenderRoom(room, k, 320, 240, 9);
  const DepthFrame b = RenderRoom(room, k, 320, 240, 9);
  const DepthFrame c = RenderRoom(room, k, 320, 240, 10);
  CHECK(a.depth_mm == b.depth_mm);
  CHECK(a.depth_mm != c.depth_mm);
  CHECK(RandomRoom(5, 0, 2500).boxes.size() == room.boxes.size());
}

TEST_CASE("Depth noise grows with the square of the distance", "[synth]") {
  // sigma = 1.5 mm * (Z / 1 m)^2, zero mean. 19200 samples: the std's own sampling
  // error is 0.5%, the rounding to whole mm adds 1/12 mm^2 of variance.
  const WallStats near = WallNoise(2000, 1), mid = WallNoise(3000, 1), far = WallNoise(4000, 1);
  CHECK(near.std_mm == Approx(1.5 * 4).epsilon(0.04));
  CHECK(mid.std_mm == Approx(1.5 * 9).epsilon(0.04));
  CHECK(far.std_mm == Approx(1.5 * 16).epsilon(0.04));
  CHECK(far.std_mm / near.std_mm == Approx(4.0).epsilon(0.06));
  CHECK(std::fabs(near.mean_error_mm) < 0.3);
  CHECK(std::fabs(far.mean_error_mm) < 1.0);
  // Another seed draws other samples with the same statistics.
  const WallStats other = WallNoise(4000, 2);
  CHECK(other.std_mm == Approx(far.std_mm).epsilon(0.04));
}

TEST_CASE("Depth noise is Gaussian-shaped: 68% within one sigma, 95% within two", "[synth]") {
  RoomSpec room = WallOnly(4000);
  room.sensor.disparity_constant = 0;
  room.sensor.dropout_rate = 0;
  const DepthFrame f = RenderRoom(room, Intrinsics::KinectV1(320, 240), 320, 240, 4);
  const double sigma = 1.5 * 16;
  double in1 = 0, in2 = 0, in3 = 0, n = 0;
  for (int v = 20; v < 220; ++v)
    for (int u = 20; u < 300; ++u) {
      const double d = std::fabs(f.at(u, v) - 4000.0);
      in1 += d <= sigma, in2 += d <= 2 * sigma, in3 += d <= 3 * sigma, n += 1;
    }
  CHECK(in1 / n == Approx(0.683).margin(0.02));
  CHECK(in2 / n == Approx(0.954).margin(0.01));
  CHECK(in3 / n == Approx(0.997).margin(0.003));
}

TEST_CASE("Random dropouts hit about dropout_rate of the pixels", "[synth]") {
  RoomSpec room = WallOnly(2500);
  room.sensor.dropout_rate = 0.02;
  const DepthFrame f = RenderRoom(room, Intrinsics::KinectV1(320, 240), 320, 240, 6);
  size_t zeros = 0;
  for (uint16_t z : f.depth_mm) zeros += z == 0;
  CHECK(static_cast<double>(zeros) / static_cast<double>(f.depth_mm.size()) == Approx(0.02).margin(0.003));
}

TEST_CASE("A rendered room is bit-identical on every platform (golden checksum)", "[synth]") {
  // Integer-only sensor model; pitch 0 keeps the ideal render free of sin/cos.
  RoomSpec room;
  room.camera_height_mm = 1100;
  room.camera_pitch_deg = 0;
  room.back_wall_mm = 4200;
  room.boxes.push_back(RoomBox{-600, 2000, 500, 400, 700, 0});
  room.boxes.push_back(RoomBox{700, 3000, 800, 500, 1500, 0});
  room.boxes.push_back(RoomBox{0, 2500, 300, 300, 300, 900});
  const DepthFrame f = RenderRoom(room, Intrinsics::KinectV1(320, 240), 320, 240, 11);
  size_t zeros = 0;
  for (uint16_t z : f.depth_mm) zeros += z == 0;
  CHECK(zeros > 0);  // shadows, edges and dropouts are in the checksum too
  CHECK(Checksum(f) == 0x8a5b991bc38c5039ull);
}

TEST_CASE("Quantisation leaves disparity steps that widen with distance", "[synth]") {
  RoomSpec room = WallOnly(3000);
  room.sensor.dropout_rate = 0;
  const DepthFrame f = RenderRoom(room, Intrinsics::KinectV1(320, 240), 320, 240, 2);
  std::set<uint16_t> values(f.depth_mm.begin(), f.depth_mm.end());
  values.erase(0);
  REQUIRE(values.size() >= 2);
  // Steps near 3 m: Z^2 / C = 9e6 / 348000 = 26 mm.
  const uint16_t first = *values.begin(), second = *std::next(values.begin());
  CHECK(second - first == Approx(26).margin(3));
}

TEST_CASE("A near box casts a projector shadow on its left", "[synth]") {
  RoomSpec room = WallOnly(4000);
  room.sensor.dropout_rate = 0;
  room.sensor.edge_dropout_rate = 0;
  room.boxes.push_back(RoomBox{0, 1500, 400, 200, 2e6f, 0});  // a pillar at 1.4-1.6 m
  const DepthFrame f = RenderRoom(room, Intrinsics::KinectV1(320, 240), 320, 240, 3);
  // Pillar front at 1.4 m spans u = 160 +- 285 * 200 / 1400 = 119..201. The shadow is
  // 285 * 75 * (1/1400 - 1/4000) = 9.9 pixels wide, left of it.
  int zeros_left = 0, zeros_right = 0;
  for (int u = 100; u < 119; ++u) zeros_left += f.at(u, 121) == 0;
  for (int u = 203; u < 222; ++u) zeros_right += f.at(u, 121) == 0;
  CHECK(zeros_left == Approx(10).margin(2));
  CHECK(zeros_right == 0);
}

TEST_CASE("CompositePerson stands the person on the floor and z-buffers them", "[synth]") {
  RoomSpec camera;
  camera.camera_pitch_deg = 5;
  const DepthFrame person = testing::BoxPersonInRoom(camera, 320, 240, 0, 2700, true);
  const Composite c = CompositePerson(person, 21);
  const Mask all = testing::NonZero(person);
  size_t truth_outside_person = 0;
  for (size_t i = 0; i < all.data.size(); ++i) truth_outside_person += c.truth.data[i] && !all.data[i];
  CHECK(truth_outside_person == 0);
  CHECK(c.truth.count() > all.count() / 2);
  // The lowest person pixels are at floor height.
  float lowest = 1e9f;
  for (int v = 0; v < person.height; ++v)
    for (int u = 0; u < person.width; ++u)
      if (person.at(u, v)) {
        const Point3 w = CameraToWorld(
            c.room, Unproject(person.intrinsics, static_cast<float>(u), static_cast<float>(v), person.at(u, v)));
        lowest = std::min(lowest, w.y);
      }
  CHECK(std::fabs(lowest) < 40);
  CHECK(c.room.boxes.size() >= 3);
  CHECK(c.frame.depth_mm != person.depth_mm);
}

}  // namespace
}  // namespace depthcap
