#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/contour/contour.h"
#include "tests/support/shared_data.h"
#include "tests/support/test_shapes.h"

using namespace depthcap;
using depthcap::testing::FillEllipse;
using depthcap::testing::FillRect;

namespace {

double DistancePixels(const FixedPoint2& a, const FixedPoint2& b) { return std::hypot(a.x - b.x, a.y - b.y) / 256.0; }

}  // namespace

TEST_CASE("ExtractBoundary refuses empty, degenerate and malformed masks", "[contour]") {
  Mask empty(40, 30);
  CHECK(ExtractBoundary(empty).status().code() == StatusCode::kNotFound);
  Mask dot(40, 30);
  dot.at(10, 10) = 1;
  CHECK(ExtractBoundary(dot).status().code() == StatusCode::kNotFound);
  Mask line(40, 30);
  FillRect(&line, 5, 7, 30, 7);
  CHECK(ExtractBoundary(line).status().code() == StatusCode::kNotFound);
  Mask bad(40, 30);
  bad.data.resize(10);
  CHECK(ExtractBoundary(bad).status().code() == StatusCode::kInvalidArgument);
  CHECK(ExtractContour(empty).status().code() == StatusCode::kNotFound);
}

TEST_CASE("Boundary starts top-left and runs clockwise on screen", "[contour]") {
  Mask m(40, 30);
  FillRect(&m, 5, 8, 20, 25);
  Result<BoundaryPolygon> b = ExtractBoundary(m);
  REQUIRE(b.ok());
  CHECK(b->pixels[0] == PixelPoint{5, 8});
  CHECK(b->pixels[1] == PixelPoint{6, 8});  // along the top edge, to the right
  CHECK(b->twice_area == 2 * 15 * 17);      // the polygon through the pixel centres
  CHECK(b->pixels.size() == 2 * 15 + 2 * 17);
}

TEST_CASE("The largest outline wins, holes and smaller blobs are ignored", "[contour]") {
  Mask m(80, 60);
  FillRect(&m, 2, 2, 12, 12);
  FillEllipse(&m, 50, 30, 20, 15);
  for (int v = 25; v < 35; ++v)
    for (int u = 45; u < 55; ++u) m.at(u, v) = 0;  // a hole
  Result<BoundaryPolygon> b = ExtractBoundary(m);
  REQUIRE(b.ok());
  for (const PixelPoint& p : b->pixels) CHECK(p.u >= 30);
  CHECK(b->pixels[0].v == 15);
}

TEST_CASE("A mask touching the image border has a closed boundary", "[contour]") {
  Mask m(20, 10);
  FillRect(&m, 0, 0, 19, 9);
  Result<BoundaryPolygon> b = ExtractBoundary(m);
  REQUIRE(b.ok());
  CHECK(b->pixels[0] == PixelPoint{0, 0});
  CHECK(b->twice_area == 2 * 19 * 9);
}

TEST_CASE("Resampling a square hits corners and midpoints exactly", "[contour]") {
  const std::vector<PixelPoint> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  Result<Contour> c = ResampleByArcLength(square, 8);
  REQUIRE(c.ok());
  const std::vector<FixedPoint2> expected = {{0, 0},       {1280, 0},    {2560, 0}, {2560, 1280},
                                             {2560, 2560}, {1280, 2560}, {0, 2560}, {0, 1280}};
  CHECK(c->points == expected);
  CHECK(c->perimeter_q16 == 40 * 65536);
}

TEST_CASE("Resampling refuses bad sample counts and degenerate polygons", "[contour]") {
  const std::vector<PixelPoint> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  CHECK(ResampleByArcLength(square, 2).status().code() == StatusCode::kInvalidArgument);
  CHECK(ResampleByArcLength({{3, 3}, {3, 3}}, 8).status().code() == StatusCode::kInvalidArgument);
  CHECK(ResampleByArcLength({{0, 0}, {5000, 0}}, 8).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("Resampled points are M, equally spaced in arc length, start on the start pixel", "[contour]") {
  Mask m(160, 120);
  FillEllipse(&m, 80, 60, 50, 35);
  Result<BoundaryPolygon> b = ExtractBoundary(m);
  REQUIRE(b.ok());
  for (int count : {16, 64, 128, 256}) {
    Result<Contour> c = ResampleByArcLength(b->pixels, count);
    REQUIRE(c.ok());
    REQUIRE(c->points.size() == static_cast<size_t>(count));
    CHECK(c->points[0] == FixedPoint2{b->pixels[0].u * 256, b->pixels[0].v * 256});
    CHECK(c->points[1].x > c->points[0].x);  // clockwise on screen from the top
    const double step = static_cast<double>(c->perimeter_q16) / 65536.0 / count;
    for (int i = 0; i < count; ++i) {
      const double d =
          DistancePixels(c->points[static_cast<size_t>(i)], c->points[static_cast<size_t>((i + 1) % count)]);
      // a chord is never longer than its arc (plus rounding) and, on a convex pixel
      // chain, never shorter than arc / sqrt(2)
      CHECK(d <= step + 0.01);
      CHECK(d >= step / std::sqrt(2.0) - 0.01);
    }
  }
}

TEST_CASE("ExtractContour works on ragged, holey real Kinect masks", "[contour][data]") {
  const std::string dir = depthcap::testing::SharedDataOrSkip("kinect-raw-640x480");
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".u16") continue;
    const Mask m = depthcap::testing::RawFrameMask(entry.path().string());
    REQUIRE(m.width == 640);
    Result<BoundaryPolygon> b = ExtractBoundary(m);
    REQUIRE(b.ok());
    CHECK(b->twice_area > 2 * 5000);  // a person, not a speck
    Result<Contour> c = ResampleByArcLength(b->pixels, kDefaultSampleCount);
    REQUIRE(c.ok());
    CHECK(c->points.size() == 128u);
    for (const FixedPoint2& p : c->points) {
      CHECK((p.x >= 0 && p.x <= 639 * 256 && p.y >= 0 && p.y <= 479 * 256));
    }
    ++frames;
  }
  CHECK(frames == 12);
}
