#include <vector>

#include <catch2/catch.hpp>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"

using namespace depthcap;

TEST_CASE("Status carries code, message and context", "[core]") {
  Status s = Status::Corruption("truncated").WithContext("a.mat");
  CHECK_FALSE(s.ok());
  CHECK(s.code() == StatusCode::kCorruption);
  CHECK(s.ToString() == "corruption: a.mat: truncated");
  CHECK(Status::Ok().WithContext("x").ok());
}

TEST_CASE("Result holds a value or an error", "[core]") {
  Result<int> good = 3;
  REQUIRE(good.ok());
  CHECK(*good == 3);
  Result<int> bad = Status::NotFound("nope");
  CHECK_FALSE(bad.ok());
  CHECK(bad.status().code() == StatusCode::kNotFound);
}

TEST_CASE("Project and Unproject are inverse", "[core]") {
  const Intrinsics k = Intrinsics::KinectV1(320, 240);
  CHECK(k.fx == 285.0);
  const Point3 p{-412.5f, 300.25f, 2675.0f};
  const Point2 q = Project(k, p);
  // The dataset's own projection: u = 160 + 285 x / z, v = 121 - 285 y / z.
  CHECK(q.u == Approx(160.0 + 285.0 * p.x / p.z));
  CHECK(q.v == Approx(121.0 - 285.0 * p.y / p.z));
  const Point3 r = Unproject(k, q.u, q.v, p.z);
  CHECK(r.x == Approx(p.x).margin(0.01));
  CHECK(r.y == Approx(p.y).margin(0.01));
}

namespace {

// A frame whose every sample names its pixel: 1 + u + 1000 v.
DepthFrame Numbered(int w, int h) {
  DepthFrame f(w, h, Intrinsics::KinectV1(w, h));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) f.at(u, v) = static_cast<uint16_t>(1 + u + 1000 * v);
  f.frame_number = 17;
  f.capture_time_us = 123456;
  return f;
}

}  // namespace

TEST_CASE("HalveResolution keeps every second row and column and halves the intrinsics", "[core]") {
  const DepthFrame full = Numbered(9, 7);  // odd sizes: the last column and row go
  const DepthFrame half = HalveResolution(full);
  REQUIRE(half.width == 4);
  REQUIRE(half.height == 3);
  REQUIRE(half.depth_mm.size() == 12);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) CHECK(half.at(u, v) == full.at(2 * u, 2 * v));
  CHECK(half.frame_number == 17);
  CHECK(half.capture_time_us == 123456);
  CHECK(half.intrinsics.fx == full.intrinsics.fx / 2);
  CHECK(half.intrinsics.cy == full.intrinsics.cy / 2);
  // A 3D point lands on the half frame's pixel u where it landed on 2u.
  const Point3 p{250.0f, -120.0f, 2000.0f};
  CHECK(Project(half.intrinsics, p).u == Approx(Project(full.intrinsics, p).u / 2));
  CHECK(Project(half.intrinsics, p).v == Approx(Project(full.intrinsics, p).v / 2));
}

TEST_CASE("AtWorkingResolution halves only frames wider than the working width", "[core]") {
  DepthFrame scratch;
  const DepthFrame qvga = Numbered(320, 240);
  CHECK(&AtWorkingResolution(qvga, &scratch) == &qvga);
  const DepthFrame vga = Numbered(640, 480);
  const DepthFrame& once = AtWorkingResolution(vga, &scratch);
  CHECK(&once == &scratch);
  CHECK(once.width == 320);
  CHECK(once.height == 240);
  CHECK(once.depth_mm == HalveResolution(vga).depth_mm);
  CHECK(once.intrinsics.fx == Intrinsics::KinectV1(320, 240).fx);
  const DepthFrame& twice = AtWorkingResolution(Numbered(1280, 960), &scratch);
  CHECK(twice.width == 320);
  CHECK(twice.at(1, 1) == 1 + 4 + 4000);
  DepthFrame malformed = Numbered(640, 480);
  malformed.depth_mm.pop_back();  // left for the stages to report
  CHECK(&AtWorkingResolution(malformed, &scratch) == &malformed);
}

TEST_CASE("Mask IoU", "[core]") {
  Mask a(4, 1), b(4, 1);
  CHECK(MaskIoU(a, b) == 1.0);
  a.at(0, 0) = a.at(1, 0) = 1;
  b.at(1, 0) = b.at(2, 0) = 1;
  CHECK(MaskIoU(a, b) == Approx(1.0 / 3.0));
}

TEST_CASE("NextSetInRow finds the first set byte a plain scan finds", "[core]") {
  // Rows of every length to 40 with set bytes at every place, alone and in runs, so
  // the eight-byte steps meet set bytes at each offset and at the row's end.
  for (int width = 0; width <= 40; ++width) {
    for (int set = -1; set < width; ++set) {
      for (int run = 1; run <= 3; ++run) {
        std::vector<uint8_t> row(static_cast<size_t>(width), 0);
        for (int k = 0; k < run && set >= 0 && set + k < width; ++k) row[static_cast<size_t>(set + k)] = 1;
        for (int from = 0; from <= width; ++from) {
          int expected = from;
          while (expected < width && row[static_cast<size_t>(expected)] == 0) ++expected;
          INFO("width " << width << " set " << set << " run " << run << " from " << from);
          REQUIRE(NextSetInRow(row.data(), from, width) == expected);
        }
      }
    }
  }
}

TEST_CASE("NextClearInRow finds the first clear byte a plain scan finds", "[core]") {
  // Rows of ones of every length to 40 with clear bytes at every place, alone and in
  // runs; the value 2 (not a mask's, but not 0) counts as set, as a plain scan has it.
  for (int width = 0; width <= 40; ++width) {
    for (int clear = -1; clear < width; ++clear) {
      for (int run = 1; run <= 3; ++run) {
        for (const uint8_t set : {uint8_t{1}, uint8_t{2}}) {
          std::vector<uint8_t> row(static_cast<size_t>(width), 1);
          if (width > 0) row[static_cast<size_t>(width / 2)] = set;
          for (int k = 0; k < run && clear >= 0 && clear + k < width; ++k) row[static_cast<size_t>(clear + k)] = 0;
          for (int from = 0; from <= width; ++from) {
            int expected = from;
            while (expected < width && row[static_cast<size_t>(expected)] != 0) ++expected;
            INFO("width " << width << " clear " << clear << " run " << run << " from " << from << " set " << int{set});
            REQUIRE(NextClearInRow(row.data(), from, width) == expected);
          }
        }
      }
    }
  }
}

TEST_CASE("Joint names round-trip", "[core]") {
  for (size_t i = 0; i < kJointCount; ++i) {
    Joint j{};
    REQUIRE(JointFromName(JointName(static_cast<Joint>(i)), &j));
    CHECK(static_cast<size_t>(j) == i);
  }
  Joint j{};
  CHECK_FALSE(JointFromName("tail", &j));
}
