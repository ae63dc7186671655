// The descriptor on real Kinect frames (ragged, holey masks): deterministic, never
// saturated, and stable under a one-pixel erosion and a 2x downsampling, both well
// below the differences between the frames' poses.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/descriptor/descriptor.h"
#include "tests/lib/descriptor/helpers.h"
#include "tests/support/shared_data.h"
#include "tests/support/test_shapes.h"

using namespace depthcap;
using depthcap::testing::Describe;
using depthcap::testing::MaxDifference;

namespace {

Mask ErodeOnePixel(const Mask& m) {  // drops set pixels with an unset 4-neighbour
  Mask out = m;
  for (int v = 1; v + 1 < m.height; ++v)
    for (int u = 1; u + 1 < m.width; ++u)
      if (m.at(u, v) && !(m.at(u - 1, v) && m.at(u + 1, v) && m.at(u, v - 1) && m.at(u, v + 1))) out.at(u, v) = 0;
  return out;
}

Mask HalfSize(const Mask& m) {  // every second pixel of every second row
  Mask out(m.width / 2, m.height / 2);
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) out.at(u, v) = m.at(2 * u, 2 * v);
  return out;
}

std::vector<Mask> RealMasks() {
  const std::string dir = depthcap::testing::SharedDataOrSkip("kinect-raw-640x480");
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".u16") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<Mask> masks;
  for (const std::string& p : paths) masks.push_back(depthcap::testing::RawFrameMask(p));
  return masks;
}

}  // namespace

TEST_CASE("Real frames: descriptors are deterministic, unsaturated and stable", "[descriptor][data]") {
  const std::vector<Mask> masks = RealMasks();
  REQUIRE(masks.size() == 12);
  for (const DescriptorParams& p : {DescriptorParams{128, 16, false}, DescriptorParams{128, 16, true}}) {
    std::vector<Descriptor> all;
    double erosion = 0, downsampling = 0;
    for (const Mask& m : masks) {
      const Descriptor d = Describe(m, p);
      CHECK(Describe(m, p) == d);
      for (uint16_t value : d.values) CHECK(value < 0xFFFF);
      erosion = std::max(erosion, MaxDifference(Describe(ErodeOnePixel(m), p), d));
      downsampling = std::max(downsampling, MaxDifference(Describe(HalfSize(m), p), d));
      all.push_back(d);
    }
    std::vector<double> between;
    for (size_t i = 0; i < all.size(); ++i)
      for (size_t j = i + 1; j < all.size(); ++j) between.push_back(MaxDifference(all[i], all[j]));
    std::sort(between.begin(), between.end());
    const double median_between = between[between.size() / 2];
    std::printf("real frames %s: max |dFD| erosion %.4f, 2x downsampling %.4f; between frames median %.4f\n",
                DescriptorParamsId(p).c_str(), erosion, downsampling, median_between);
    CHECK(erosion < median_between);
    CHECK(downsampling < median_between);
  }
}
