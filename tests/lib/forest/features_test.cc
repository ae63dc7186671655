#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lib/forest/features.h"
#include "lib/forest/patch.h"
#include "lib/forest/rng.h"

namespace depthcap::forest {
namespace {

// A 48x36 frame: a "person" of varied depth with a hole, a background wall outside
// the mask, and a masked pixel without a reading.
struct Crafted {
  DepthFrame frame{48, 36, Intrinsics::KinectV1(48, 36)};
  Mask mask{48, 36};
  Crafted() {
    for (int v = 0; v < 36; ++v) {
      for (int u = 0; u < 48; ++u) {
        frame.at(u, v) = static_cast<uint16_t>(3500);  // the wall, not the person
        if (u >= 10 && u < 30 && v >= 4 && v < 33) {
          mask.at(u, v) = 1;
          frame.at(u, v) = static_cast<uint16_t>(900 + 37 * u + 11 * v + (u * v) % 13);
        }
      }
    }
    frame.at(15, 10) = 0;  // no reading inside the mask
    mask.at(20, 20) = 0;   // a hole in the mask
  }
};

// floor(a / 2^24) for any a, by plain division (the tested code shifts).
int64_t FloorDiv24(int64_t a) {
  const int64_t d = int64_t{1} << 24;
  return a >= 0 ? a / d : -((-a + d - 1) / d);
}

// The feature as the header defines it, straight off the whole frame and mask.
int32_t BruteForce(const Crafted& c, const DepthFeature& f, int u, int v) {
  const int32_t d = c.frame.at(u, v);
  const int64_t r = (int64_t{1} << 24) / d;
  auto read = [&](int64_t du, int64_t dv) -> int32_t {
    const int64_t x = u + FloorDiv24(du * r + (int64_t{1} << 23)), y = v + FloorDiv24(dv * r + (int64_t{1} << 23));
    if (x < 0 || y < 0 || x >= c.frame.width || y >= c.frame.height) return d + kOffPersonStepMm;
    const int xi = static_cast<int>(x), yi = static_cast<int>(y);
    if (c.mask.at(xi, yi) == 0 || c.frame.at(xi, yi) == 0) return d + kOffPersonStepMm;
    return c.frame.at(xi, yi);
  };
  return read(f.ux, f.uy) - read(f.vx, f.vy);
}

TEST_CASE("depth-comparison features match a brute-force computation", "[forest][features]") {
  const Crafted c;
  const DepthPatch patch(c.frame, c.mask);
  REQUIRE(patch.x0() == 10);
  REQUIRE(patch.y0() == 4);
  REQUIRE(patch.width() == 20);
  REQUIRE(patch.height() == 29);
  Rng rng(5);
  long compared = 0, background_seen = 0, person_seen = 0;
  for (int k = 0; k < 200; ++k) {
    DepthFeature f{static_cast<int32_t>(rng.Between(-40000, 40000)), static_cast<int32_t>(rng.Between(-40000, 40000)),
                   static_cast<int32_t>(rng.Between(-40000, 40000)), static_cast<int32_t>(rng.Between(-40000, 40000))};
    if (k % 4 == 0) f.vx = f.vy = 0;
    for (int v = 0; v < 36; ++v) {
      for (int u = 0; u < 48; ++u) {
        if (c.mask.at(u, v) == 0 || c.frame.at(u, v) == 0) continue;
        const int32_t d = c.frame.at(u, v);
        const int32_t got = FeatureValue(patch, f, {u, v, d, DepthReciprocal(d)});
        REQUIRE(got == BruteForce(c, f, u, v));
        ++compared;
        background_seen += std::abs(got) > 5000;
        person_seen += std::abs(got) < 5000;
      }
    }
  }
  CHECK(compared > 100000);
  CHECK(background_seen > 1000);  // probes left the person, the image, hit the hole
  CHECK(person_seen > 1000);
}

TEST_CASE("a probe offset is the offset over the depth, within a pixel", "[forest][features]") {
  for (int32_t d = 300; d <= 8000; d += 7) {
    for (int32_t o : {-200000, -123457, -999, 0, 1, 4567, 85000, 200000}) {
      const double exact = static_cast<double>(o) / d;
      INFO("offset " << o << " depth " << d);
      CHECK(std::abs(static_cast<double>(ProbeOffset(o, DepthReciprocal(d))) - exact) <= 1.0);
    }
  }
}

TEST_CASE("leaving the body is the same step at any depth", "[forest][features]") {
  // One flat person, once at 2 m and once at 4 m: a feature whose probe leaves them
  // (to the right, past the image) against the pixel itself reads the same.
  const DepthFeature leaves{400000, 0, 0, 0}, stays{0, 0, 0, 0};
  for (int32_t depth : {2000, 4000}) {
    DepthFrame frame(48, 36, Intrinsics::KinectV1(48, 36));
    Mask mask(48, 36);
    for (int v = 4; v < 30; ++v)
      for (int u = 10; u < 20; ++u) frame.at(u, v) = static_cast<uint16_t>(depth), mask.at(u, v) = 1;
    const DepthPatch patch(frame, mask);
    const ProbeOrigin x{12, 10, depth, DepthReciprocal(depth)};
    INFO("depth " << depth);
    CHECK(FeatureValue(patch, leaves, x) == kOffPersonStepMm);
    CHECK(FeatureValue(patch, stays, x) == 0);
    CHECK(ProbeDepth(patch, 40, 10, x) == depth + kOffPersonStepMm);
  }
}

TEST_CASE("the patch reads 0 off the person and outside the image", "[forest][features]") {
  const Crafted c;
  const DepthPatch patch(c.frame, c.mask);
  CHECK(patch.Read(5, 5) == 0);    // the wall: outside the mask
  CHECK(patch.Read(15, 10) == 0);  // masked, no reading
  CHECK(patch.Read(20, 20) == 0);  // the mask's hole
  CHECK(patch.Read(-100000, 3) == 0);
  CHECK(patch.Read(12, 1LL << 40) == 0);
  CHECK(patch.Read(12, 7) == c.frame.at(12, 7));
  CHECK(DepthPatch(c.frame, Mask(48, 36)).empty());
}

TEST_CASE("the patch's box is the mask's, wherever its pixels lie in the row", "[forest][features]") {
  Rng rng(9);
  for (int k = 0; k < 300; ++k) {
    const int w = static_cast<int>(rng.Between(1, 70)), h = static_cast<int>(rng.Between(1, 9));
    DepthFrame frame(w, h, Intrinsics::KinectV1(w, h));
    Mask mask(w, h);
    int min_u = w, max_u = -1, min_v = h, max_v = -1;
    const int n = static_cast<int>(rng.Between(0, 4));
    for (int i = 0; i < n; ++i) {
      const int u = static_cast<int>(rng.Below(static_cast<uint64_t>(w))),
                v = static_cast<int>(rng.Below(static_cast<uint64_t>(h)));
      mask.at(u, v) = 1;
      frame.at(u, v) = static_cast<uint16_t>(1000 + i);
      min_u = std::min(min_u, u), max_u = std::max(max_u, u), min_v = std::min(min_v, v), max_v = std::max(max_v, v);
    }
    const DepthPatch p(frame, mask);
    INFO(w << "x" << h << ", " << n << " pixels");
    REQUIRE(p.empty() == (n == 0));
    if (n == 0) continue;
    CHECK(p.x0() == min_u);
    CHECK(p.y0() == min_v);
    CHECK(p.width() == max_u - min_u + 1);
    CHECK(p.height() == max_v - min_v + 1);
  }
  DepthFrame frame(16, 4, Intrinsics::KinectV1(16, 4));
  Mask mask(16, 4);
  mask.at(3, 2) = 1;  // set, but no reading there
  CHECK(DepthPatch(frame, mask).empty());
}

TEST_CASE("the generator gives the published splitmix64 numbers and bounded draws", "[forest][rng]") {
  uint64_t state = 0;
  CHECK(SplitMix64(&state) == 0xE220A8397B1DCDAFull);
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t x = a.Next();
    CHECK(x == b.Next());
    differs |= x != c.Next();
    const int64_t y = a.Between(-3, 3);
    CHECK(y >= -3);
    CHECK(y <= 3);
    b.Between(-3, 3);
    c.Between(-3, 3);
  }
  CHECK(differs);
}

}  // namespace
}  // namespace depthcap::forest
