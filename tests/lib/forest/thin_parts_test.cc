// The thin parts' extra voters (EstimatorOptions::thin_part_mm): which pixels they
// are, against a brute-force scan, and that they vote for the limb joints only.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "lib/forest/estimate.h"
#include "lib/forest/patch.h"
#include "tests/lib/forest/synthetic_frames.h"

namespace depthcap::forest {
namespace {

using testing::RenderFrames;
using testing::SyntheticFrame;

// The person's run of pixels through (u, v) along one axis (du, dv), scanned pixel
// by pixel from it both ways.
int RunThrough(const DepthPatch& patch, int u, int v, int du, int dv) {
  int run = 1;
  for (int k = 1; patch.Read(u - du * k, v - dv * k) != 0; ++k) ++run;
  for (int k = 1; patch.Read(u + du * k, v + dv * k) != 0; ++k) ++run;
  return run;
}

// ThinPartPixels' contract, pixel by pixel over the whole image.
std::vector<GridPixel> BruteForceThinPixels(const DepthFrame& frame, const DepthPatch& patch, int stride,
                                            int32_t thin_mm) {
  std::vector<GridPixel> out;
  const int step = stride / 2 > 1 ? stride / 2 : 1;
  if (thin_mm <= 0 || step == stride) return out;
  const FixedCamera cam(frame.intrinsics);
  const int64_t limit = int64_t{thin_mm} << 24;
  for (int v = 0; v < frame.height; v += step) {
    for (int u = 0; u < frame.width; u += step) {
      const int32_t d = patch.Read(u, v);
      if (d == 0 || (u % stride == 0 && v % stride == 0)) continue;
      const bool thin_row = int64_t{RunThrough(patch, u, v, 1, 0)} * d * cam.inv_fx_q24 <= limit;
      const bool thin_column = int64_t{RunThrough(patch, u, v, 0, 1)} * d * cam.inv_fy_q24 <= limit;
      if (thin_row || thin_column) out.push_back({u, v});
    }
  }
  return out;
}

TEST_CASE("the thin parts' pixels are those a brute-force scan finds", "[forest][estimate]") {
  const std::vector<SyntheticFrame> frames = RenderFrames(2, 0.25, 5);
  REQUIRE(frames.size() >= 8);
  size_t found = 0;
  for (const SyntheticFrame& f : frames) {
    const DepthPatch patch(f.frame, f.mask);
    REQUIRE(!patch.empty());
    const FixedCamera cam(f.frame.intrinsics);
    for (int stride : {1, 2, 3, 4, 5, 7}) {
      for (int32_t thin_mm : {0, 60, 100, 180, 2000}) {
        const std::vector<GridPixel> fast = ThinPartPixels(patch, cam, stride, thin_mm);
        CHECK(fast == BruteForceThinPixels(f.frame, patch, stride, thin_mm));
        found += fast.size();
      }
    }
  }
  CHECK(found > 1000);  // the comparison saw thin parts, not only empty lists
}

// A 320x240 frame at 2000 mm: a block 60 pixels wide (about 420 mm) with a bar of 6
// pixels (about 42 mm) standing on it.
struct BlockAndBar {
  DepthFrame frame{320, 240, Intrinsics::KinectV1(320, 240)};
  Mask mask{320, 240};

  BlockAndBar() {
    auto fill = [&](int u0, int u1, int v0, int v1) {
      for (int v = v0; v < v1; ++v) {
        for (int u = u0; u < u1; ++u) frame.at(u, v) = 2000, mask.at(u, v) = 1;
      }
    };
    fill(130, 190, 120, 200);  // the block
    fill(157, 163, 60, 120);   // the bar above it
  }
};

TEST_CASE("only a part at most thin_mm wide gives thin pixels", "[forest][estimate]") {
  const BlockAndBar scene;
  const DepthPatch patch(scene.frame, scene.mask);
  const FixedCamera cam(scene.frame.intrinsics);
  const std::vector<GridPixel> thin = ThinPartPixels(patch, cam, 4, 100);
  REQUIRE(!thin.empty());
  for (const GridPixel& g : thin) {
    CHECK(g.u >= 157);
    CHECK(g.u < 163);
    CHECK(g.v < 120);  // in the bar; the block is wider both ways
    CHECK((g.u % 2 == 0 && g.v % 2 == 0));
    CHECK(!(g.u % 4 == 0 && g.v % 4 == 0));
  }
  // 30 grid rows (60..118) x 3 grid columns (158, 160, 162), less the stride's own
  // pixels (160 on the rows that are multiples of 4: 15 of them).
  CHECK(thin.size() == 30 * 3 - 15);
  CHECK(ThinPartPixels(patch, cam, 4, 30).empty());  // the bar is wider than 30 mm
  CHECK(ThinPartPixels(patch, cam, 4, 0).empty());
  CHECK(ThinPartPixels(patch, cam, 1, 100).empty());  // step 1 is the stride itself
}

TEST_CASE("the thin parts' pixels vote for the limb joints only", "[forest][estimate]") {
  const BlockAndBar scene;
  // One tree, one leaf: every joint voted at the pixel's own point.
  Forest forest;
  forest.trees.resize(1);
  for (size_t j = 0; j < kJointCount; ++j) forest.trees[0].votes.push_back({0, 0, 0, static_cast<uint8_t>(j), 100});
  forest.trees[0].leaf_begin = {0, static_cast<uint32_t>(kJointCount)};
  EstimatorOptions without;
  without.thin_part_mm = 0;
  EstimatorOptions with;
  with.thin_part_mm = 100;
  EstimateStats a, b;
  const Result<Skeleton> plain = EstimateSkeleton(forest, scene.frame, scene.mask, without, &a);
  const Result<Skeleton> thin = EstimateSkeleton(forest, scene.frame, scene.mask, with, &b);
  REQUIRE(plain.ok());
  REQUIRE(thin.ok());
  CHECK(a.thin_pixels == 0);
  REQUIRE(b.thin_pixels > 0);
  CHECK(b.stride == a.stride);
  CHECK(b.pixels == a.pixels);
  const DepthPatch patch(scene.frame, scene.mask);
  CHECK(static_cast<size_t>(b.thin_pixels) ==
        ThinPartPixels(patch, FixedCamera(scene.frame.intrinsics), b.stride, 100).size());
  int limbs = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Joint joint = static_cast<Joint>(j);
    if (!IsLimbJoint(joint)) {
      CHECK((*thin)[joint].position.x == (*plain)[joint].position.x);
      CHECK((*thin)[joint].position.y == (*plain)[joint].position.y);
      CHECK((*thin)[joint].position.z == (*plain)[joint].position.z);
    } else {
      ++limbs;
    }
  }
  CHECK(limbs == 8);
  CHECK(b.votes - a.votes == static_cast<long>(b.thin_pixels) * limbs);
}

TEST_CASE("the limb joints are the bone-bounded ones", "[forest][estimate]") {
  for (size_t j = 0; j < kJointCount; ++j) CHECK(IsLimbJoint(static_cast<Joint>(j)) == (kDefaultMaxBoneMm[j] > 0));
}

}  // namespace
}  // namespace depthcap::forest
