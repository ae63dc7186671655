// SegmentPerson on the real raw Kinect frames (640x480, upper body, far background cut
// to 0): hands and forearms held toward the camera, nearer than the body and cut off
// from it by their depth step or a shadow band, stay in the person's mask.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "lib/io/recording.h"
#include "lib/segment/segment.h"
#include "tests/support/shared_data.h"

namespace depthcap {
namespace {

uint16_t MedianNonZero(const DepthFrame& f) {
  std::vector<uint16_t> z;
  for (uint16_t d : f.depth_mm)
    if (d) z.push_back(d);
  if (z.empty()) return 0;
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
  return z[z.size() / 2];
}

// The "near blobs": 8-connected groups of pixels at least `nearer_mm` nearer than the
// frame's median depth (the body), of at least min_pixels, with a body pixel (depth
// within 150 mm of the median) within `reach_px`: hands and forearms reaching out.
std::vector<std::vector<size_t>> NearBlobs(const DepthFrame& f, int nearer_mm, size_t min_pixels, int reach_px) {
  const int median = MedianNonZero(f);
  auto near = [&](size_t i) { return f.depth_mm[i] != 0 && f.depth_mm[i] + nearer_mm <= median; };
  auto body = [&](int u, int v) {
    const int z = f.at(u, v);
    return z != 0 && std::abs(z - median) <= 150;
  };
  std::vector<uint8_t> seen(f.depth_mm.size(), 0);
  std::vector<std::vector<size_t>> blobs;
  for (size_t start = 0; start < f.depth_mm.size(); ++start) {
    if (seen[start] || !near(start)) continue;
    std::vector<size_t> blob{start};
    seen[start] = 1;
    for (size_t k = 0; k < blob.size(); ++k) {
      const int u = static_cast<int>(blob[k] % static_cast<size_t>(f.width));
      const int v = static_cast<int>(blob[k] / static_cast<size_t>(f.width));
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int nu = u + du, nv = v + dv;
          if (nu < 0 || nv < 0 || nu >= f.width || nv >= f.height) continue;
          const size_t j = f.index(nu, nv);
          if (!seen[j] && near(j)) seen[j] = 1, blob.push_back(j);
        }
    }
    if (blob.size() < min_pixels) continue;
    bool touches = false;
    for (size_t k = 0; k < blob.size() && !touches; k += 7) {
      const int u = static_cast<int>(blob[k] % static_cast<size_t>(f.width));
      const int v = static_cast<int>(blob[k] / static_cast<size_t>(f.width));
      for (int dv = -reach_px; dv <= reach_px && !touches; dv += 2)
        for (int du = -reach_px; du <= reach_px && !touches; du += 2) {
          const int nu = u + du, nv = v + dv;
          touches = nu >= 0 && nv >= 0 && nu < f.width && nv < f.height && body(nu, nv);
        }
    }
    if (touches) blobs.push_back(std::move(blob));
  }
  return blobs;
}

TEST_CASE("SegmentPerson keeps the hands held toward the camera on real Kinect frames", "[segment][kinect]") {
  const std::string dir = testing::SharedDataOrSkip("kinect-raw-640x480");
  const Result<DepthSequence> seq = ReadRecording(dir);
  REQUIRE(seq.ok());
  REQUIRE(seq->frames.size() >= 10);
  size_t blobs_total = 0, blobs_kept = 0;
  for (const DepthFrame& f : seq->frames) {
    const Result<Segmentation> seg = SegmentPerson(f);
    REQUIRE(seg.ok());
    for (const std::vector<size_t>& blob : NearBlobs(f, 250, 400, 16)) {
      size_t covered = 0;
      for (size_t i : blob) covered += seg->mask.data[i];
      ++blobs_total;
      blobs_kept += covered * 10 >= blob.size() * 9;  // 90% of the blob in the mask
      if (covered * 10 < blob.size() * 9)
        std::printf("frame %u: blob of %zu px at pixel %zu, %zu in the mask\n", static_cast<unsigned>(f.frame_number),
                    blob.size(), blob[0], covered);
    }
  }
  std::printf("kinect raw: %zu near blobs touching the body, %zu kept in the mask\n", blobs_total, blobs_kept);
  CHECK(blobs_total >= 6);  // the data has hands toward the camera in several frames
  CHECK(blobs_kept == blobs_total);
}

TEST_CASE("SegmentPerson keeps both hands of depth-data-1028894671", "[segment][kinect]") {
  const std::string dir = testing::SharedDataOrSkip("kinect-raw-640x480");
  const Result<DepthSequence> seq = ReadRecording(dir + "/depth-data-1028894671.u16");
  REQUIRE(seq.ok());
  const DepthFrame& f = seq->frames.at(0);
  const std::vector<std::vector<size_t>> blobs = NearBlobs(f, 250, 400, 16);
  REQUIRE(blobs.size() >= 2);
  const Result<Segmentation> seg = SegmentPerson(f);
  REQUIRE(seg.ok());
  for (const std::vector<size_t>& blob : blobs) {
    size_t covered = 0;
    for (size_t i : blob) covered += seg->mask.data[i];
    CHECK(covered * 10 >= blob.size() * 9);
  }
}

}  // namespace
}  // namespace depthcap
