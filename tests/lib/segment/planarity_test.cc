// PlaneShares on scenes whose geometry is known: a tilted wall is one plane, a
// box's corner two, a ball none; shares are non-decreasing and repeatable.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "lib/segment/planarity.h"

namespace depthcap {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// Depth (mm) where pixel (u, v)'s ray meets the plane n . P = d (n a unit normal, mm).
double RayMeetsPlane(const Intrinsics& k, int u, int v, const double n[3], double d) {
  const double rx = (u - k.cx) / k.fx, ry = (v - k.cy) / k.fy;
  return d / (n[0] * rx + n[1] * ry + n[2]);
}

// Small, repeatable depth noise of at most +-4 mm (below every tolerance).
int Noise(int u, int v) {
  return static_cast<int>((static_cast<uint32_t>(u) * 73856093u ^ static_cast<uint32_t>(v) * 19349663u) % 9) - 4;
}

// A frame whose pixels in [u0, u1] x [v0, v1] get depth(u, v) (0 for none), and the
// labels making every such pixel region 0.
struct Scene {
  DepthFrame frame{kWidth, kHeight, Intrinsics::KinectV1(kWidth, kHeight)};
  RegionLabels labels;

  Scene(int u0, int v0, int u1, int v1, const std::function<double(int, int)>& depth) {
    labels.min_u = 0, labels.min_v = 0, labels.max_u = kWidth - 1, labels.max_v = kHeight - 1;
    labels.label.assign(static_cast<size_t>(kWidth * kHeight), -1);
    Region r;
    r.min_u = u1, r.max_u = u0, r.min_v = v1, r.max_v = v0;
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) {
        const double z = depth(u, v);
        if (z <= 0) continue;
        frame.at(u, v) = static_cast<uint16_t>(std::lround(z) + Noise(u, v));
        labels.label[labels.index(u, v)] = 0;
        ++r.pixel_count, r.depth_sum_mm += frame.at(u, v);
        r.min_u = std::min(r.min_u, u), r.max_u = std::max(r.max_u, u);
        r.min_v = std::min(r.min_v, v), r.max_v = std::max(r.max_v, v);
      }
    labels.regions.push_back(r);
  }
};

// A plane through (0, 0, 2000 mm) turned `degrees` about the vertical axis.
std::function<double(int, int)> TurnedWall(const Intrinsics& k, double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  const double n[3] = {std::sin(a), 0, std::cos(a)};
  const double d = 2000 * n[2];
  return [=](int u, int v) { return RayMeetsPlane(k, u, v, n, d); };
}

}  // namespace

TEST_CASE("A turned wall is one plane", "[segment][planarity]") {
  const Intrinsics k = Intrinsics::KinectV1(kWidth, kHeight);
  const Scene wall(100, 60, 220, 180, TurnedWall(k, 35));
  const std::vector<double> shares = PlaneShares(wall.frame, wall.labels, 0);
  REQUIRE(shares.size() == 1);
  CHECK(shares[0] >= 0.95);
}

TEST_CASE("A box's corner needs a second plane", "[segment][planarity]") {
  const Intrinsics k = Intrinsics::KinectV1(kWidth, kHeight);
  const auto left = TurnedWall(k, 40), right = TurnedWall(k, -40);
  const int corner = static_cast<int>(k.cx);  // both faces meet on the optical axis's column
  const Scene box(100, 60, 220, 180, [&](int u, int v) { return u < corner ? left(u, v) : right(u, v); });
  PlanarityOptions two;
  two.planes = 2;
  const std::vector<double> shares = PlaneShares(box.frame, box.labels, 0, two);
  REQUIRE(shares.size() == 2);
  // Each face is about half the region; a plane through three nearby samples (mostly
  // of one row) fits its face only roughly, so neither share reaches the whole.
  CHECK(shares[0] >= 0.3);
  CHECK(shares[0] <= 0.6);  // one face, not both
  CHECK(shares[1] >= 0.8);  // both faces
  CHECK(shares[1] >= shares[0]);
}

TEST_CASE("A ball is no plane", "[segment][planarity]") {
  const Intrinsics k = Intrinsics::KinectV1(kWidth, kHeight);
  const double radius = 300, centre_z = 2000;
  // The ball's near surface: the ray's first meeting with the sphere, 0 where it misses.
  const auto ball = [&](int u, int v) {
    const double rx = (u - k.cx) / k.fx, ry = (v - k.cy) / k.fy;
    const double a = rx * rx + ry * ry + 1, b = -2 * centre_z, c = centre_z * centre_z - radius * radius;
    const double disc = b * b - 4 * a * c;
    return disc < 0 ? 0.0 : (-b - std::sqrt(disc)) / (2 * a);
  };
  const Scene scene(0, 0, kWidth - 1, kHeight - 1, ball);
  REQUIRE(scene.labels.regions[0].pixel_count > 1000);
  PlanarityOptions two;
  two.planes = 2;
  const std::vector<double> shares = PlaneShares(scene.frame, scene.labels, 0, two);
  CHECK(shares[0] < 0.5);
  CHECK(shares[1] >= shares[0]);
  CHECK(shares[1] < 0.8);
}

TEST_CASE("PlaneShares repeats itself and needs three points", "[segment][planarity]") {
  const Intrinsics k = Intrinsics::KinectV1(kWidth, kHeight);
  const Scene wall(40, 30, 280, 210, TurnedWall(k, -20));
  PlanarityOptions three;
  three.planes = 3;
  const std::vector<double> once = PlaneShares(wall.frame, wall.labels, 0, three);
  CHECK(PlaneShares(wall.frame, wall.labels, 0, three) == once);
  CHECK(once[0] <= once[1]);
  CHECK(once[1] <= once[2]);

  const Scene two_pixels(10, 10, 11, 10, TurnedWall(k, 0));
  REQUIRE(two_pixels.labels.regions[0].pixel_count == 2);
  CHECK(PlaneShares(two_pixels.frame, two_pixels.labels, 0, three) == std::vector<double>(3, 0.0));
}

}  // namespace depthcap
