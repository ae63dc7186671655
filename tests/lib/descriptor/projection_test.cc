// Side and top projections of the person's 3D points (projection.h): what they show
// that the front outline cannot, translation invariance, errors, determinism.
#include <catch2/catch.hpp>

#include <cfenv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lib/descriptor/projection.h"
#include "tests/lib/descriptor/helpers.h"
#include "tests/support/box_person.h"

using namespace depthcap;
using depthcap::testing::BoxPerson;
using depthcap::testing::BoxScene;
using depthcap::testing::RenderBoxes;

namespace {

const DescriptorParams kFront{128, 16, true};
const DescriptorParams kViews[] = {{128, 16, true}, {64, 8, true}};
const ProjectionParams kDefaults;

ProjectionMasks Project(const BoxScene& s, const ProjectionParams& p = kDefaults) {
  Result<ProjectionMasks> m = ProjectPerson(s.frame, s.mask, p);
  REQUIRE(m.ok());
  return *m;
}

Descriptor DescribeViews(const BoxScene& s, const DescriptorParams& d) {
  Result<Descriptor> r = DescribeProjections(s.frame, s.mask, kDefaults, d);
  REQUIRE(r.ok());
  return *r;
}

struct Extent {
  int width = 0, height = 0;
};

Extent BoundingBox(const Mask& m) {
  int u0 = m.width, u1 = -1, v0 = m.height, v1 = -1;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u)
      if (m.at(u, v) != 0) u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  return u1 < 0 ? Extent{} : Extent{u1 - u0 + 1, v1 - v0 + 1};
}

// Pixels reached from (u, v) through 4-neighbours of the same value.
size_t FloodCount(const Mask& m, int u, int v, std::vector<uint8_t>* seen) {
  const uint8_t value = m.at(u, v);
  std::vector<std::pair<int, int>> stack{{u, v}};
  size_t count = 0;
  while (!stack.empty()) {
    auto [x, y] = stack.back();
    stack.pop_back();
    if (x < 0 || y < 0 || x >= m.width || y >= m.height || (*seen)[m.index(x, y)] || m.at(x, y) != value) continue;
    (*seen)[m.index(x, y)] = 1;
    ++count;
    stack.insert(stack.end(), {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}});
  }
  return count;
}

// One 4-connected set region, and every unset pixel connected to the border (no holes).
bool IsOneSolidBlob(const Mask& m) {
  std::vector<uint8_t> seen(m.data.size(), 0);
  size_t first_set = m.data.size();
  for (size_t i = 0; i < m.data.size(); ++i)
    if (m.data[i] != 0) first_set = std::min(first_set, i);
  if (first_set == m.data.size() || m.at(0, 0) != 0) return false;
  const int u = static_cast<int>(first_set % static_cast<size_t>(m.width));
  const int v = static_cast<int>(first_set / static_cast<size_t>(m.width));
  return FloodCount(m, u, v, &seen) == m.count() && FloodCount(m, 0, 0, &seen) == m.data.size() - m.count();
}

}  // namespace

TEST_CASE("A flat person's side view is thin and tall, and each view is one solid blob", "[descriptor][projection]") {
  const BoxScene plain = RenderBoxes(BoxPerson(0, 2500, false));
  const ProjectionMasks m = Project(plain);
  CHECK(m.point_count == plain.mask.count());
  const Extent side = BoundingBox(m.side);
  std::printf("side view of the plain person: %d x %d cells\n", side.width, side.height);
  CHECK(side.height >= 60);  // 1700 mm of 25 mm cells, less the rounding
  CHECK(side.height <= 72);
  CHECK(side.height >= 3 * side.width);
  CHECK(IsOneSolidBlob(m.side));
  CHECK(IsOneSolidBlob(m.top));
  const Extent top = BoundingBox(m.top);
  CHECK(top.width >= 22);  // 600 mm from elbow to elbow
  CHECK(top.width <= 26);
}

TEST_CASE("A forward arm changes the side and top views more than the front outline", "[descriptor][projection]") {
  const BoxScene plain = RenderBoxes(BoxPerson(0, 2500, false));
  const BoxScene punch = RenderBoxes(BoxPerson(0, 2500, true));
  const uint64_t front = SquaredDistance(testing::Describe(plain.mask, kFront), testing::Describe(punch.mask, kFront));
  CHECK(BoundingBox(Project(punch).side).width >= BoundingBox(Project(plain).side).width + 18);  // 500 mm nearer
  for (const DescriptorParams& d : kViews) {
    const uint64_t views = SquaredDistance(DescribeViews(plain, d), DescribeViews(punch, d));
    std::printf("punch vs plain, %s: front %llu, side+top %llu (Q30)\n", DescriptorParamsId(d).c_str(),
                static_cast<unsigned long long>(front), static_cast<unsigned long long>(views));
    CHECK(views > 10 * front + 1000000);  // 1e6 Q30 = 0.001: well above rounding
  }
}

TEST_CASE("Moving the person 500 mm back and sideways hardly changes the descriptors", "[descriptor][projection]") {
  struct Place {
    double x, z;
  };
  for (bool arm : {false, true}) {
    const BoxScene here = RenderBoxes(BoxPerson(0, 2500, arm));
    for (Place there : {Place{500, 3000}, Place{-500, 2000}, Place{37, 2513}}) {
      const BoxScene moved = RenderBoxes(BoxPerson(there.x, there.z, arm));
      for (const DescriptorParams& d : kViews) {
        const Descriptor a = DescribeViews(here, d), b = DescribeViews(moved, d);
        const double worst = testing::MaxDifference(a, b);
        std::printf("moved to (%g, %g), arm %d, %s: max |dFD| = %.4f, squared %llu\n", there.x, there.z, arm,
                    DescriptorParamsId(d).c_str(), worst, static_cast<unsigned long long>(SquaredDistance(a, b)));
        CHECK(worst <= 0.05);  // measured up to 0.031: the front against the back plane, +-1 cell
        const uint64_t arm_effect = SquaredDistance(DescribeViews(RenderBoxes(BoxPerson(0, 2500, !arm)), d), a);
        CHECK(SquaredDistance(a, b) * 20 < arm_effect);  // measured over 100 times smaller
      }
    }
  }
}

TEST_CASE("Points off the grid are dropped", "[descriptor][projection]") {
  BoxScene s = RenderBoxes(BoxPerson(0, 2500, false));
  const ProjectionMasks before = Project(s);
  s.mask.at(5, 5) = 1;  // a stray pixel 3 m behind the person, well off the 2.4 m grid
  s.frame.at(5, 5) = 5500;
  const ProjectionMasks after = Project(s);
  CHECK(after.point_count == before.point_count + 1);
  CHECK(after.side.data == before.side.data);
  CHECK(after.top.data == before.top.data);
}

TEST_CASE("A gappy surface still closes into one blob per view", "[descriptor][projection]") {
  BoxScene s = RenderBoxes(BoxPerson(0, 2500, true));
  for (int v = 0; v < s.frame.height; v += 3)  // every third row and column without a reading
    for (int u = 0; u < s.frame.width; ++u) s.frame.at(u, v) = 0;
  for (int u = 0; u < s.frame.width; u += 3)
    for (int v = 0; v < s.frame.height; ++v) s.frame.at(u, v) = 0;
  ProjectionParams fine = kDefaults;
  fine.cell_mm = 8;  // smaller than a pixel's footprint: lines without points appear
  fine.size = 320;
  const ProjectionMasks m = Project(s, fine);
  CHECK(IsOneSolidBlob(m.side));
  CHECK(IsOneSolidBlob(m.top));
  CHECK(DescribeProjectionMasks(m, kFront).ok());
}

TEST_CASE("Too few points are NotFound, bad parameters InvalidArgument naming the field", "[descriptor][projection]") {
  BoxScene s = RenderBoxes(BoxPerson(0, 2500, false));
  const Mask empty(s.frame.width, s.frame.height);
  CHECK(ProjectPerson(s.frame, empty, kDefaults).status().code() == StatusCode::kNotFound);
  Mask few = empty;
  for (int u = 150; u < 160; ++u) few.at(u, 120) = 1;
  const Status too_few = DescribeProjections(s.frame, few, kDefaults, kFront).status();
  CHECK(too_few.code() == StatusCode::kNotFound);
  CHECK(too_few.message().find("min_points") != std::string::npos);
  DepthFrame no_depth = s.frame;
  std::fill(no_depth.depth_mm.begin(), no_depth.depth_mm.end(), 0);
  CHECK(ProjectPerson(no_depth, s.mask, kDefaults).status().code() == StatusCode::kNotFound);

  const auto bad = [&](ProjectionParams p, const char* field) {
    const Status st = ProjectPerson(s.frame, s.mask, p).status();
    CHECK(st.code() == StatusCode::kInvalidArgument);
    CHECK(st.message().find(field) != std::string::npos);
  };
  bad({.cell_mm = 0}, "cell_mm");
  bad({.size = 4}, "size");
  bad({.body_depth_mm = -1}, "body_depth_mm");
  bad({.min_points = 0}, "min_points");
  const Status bad_descriptor = DescribeProjections(s.frame, s.mask, kDefaults, {100, 16, true}).status();
  CHECK(bad_descriptor.code() == StatusCode::kInvalidArgument);
  CHECK(bad_descriptor.message().find("sample_count") != std::string::npos);
  CHECK(ProjectPerson(s.frame, Mask(10, 10), kDefaults).status().code() == StatusCode::kInvalidArgument);
  DepthFrame no_focal = s.frame;
  no_focal.intrinsics.fx = 0;
  CHECK(ProjectPerson(no_focal, s.mask, kDefaults).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("Projection descriptors are integer-only: same bits in every FP rounding mode", "[descriptor][projection]") {
  const BoxScene s = RenderBoxes(BoxPerson(120, 2700, true));
  const Descriptor reference = DescribeViews(s, kFront);
  CHECK(DescribeViews(s, kFront) == reference);
  const int saved = std::fegetround();
  for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
    std::fesetround(mode);
    Result<Descriptor> again = DescribeProjections(s.frame, s.mask, kDefaults, kFront);
    std::fesetround(saved);
    REQUIRE(again.ok());
    CHECK(*again == reference);
  }
  CHECK(reference.values.size() == 32);
}
