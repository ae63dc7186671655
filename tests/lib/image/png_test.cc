#include <zlib.h>
#include <catch2/catch.hpp>

#include "lib/image/png.h"
#include "lib/image/rgb_image.h"

using namespace depthcap;

namespace {
uint32_t Get32(const std::vector<uint8_t>& b, size_t p) {
  return static_cast<uint32_t>(b[p]) << 24 | static_cast<uint32_t>(b[p + 1]) << 16 |
         static_cast<uint32_t>(b[p + 2]) << 8 | b[p + 3];
}
}  // namespace

TEST_CASE("PNG: chunks, CRCs and pixels decode back", "[image]") {
  RgbImage img(5, 3, Rgb{1, 2, 3});
  img.Set(4, 2, Rgb{200, 100, 50});
  img.Set(9, 9, Rgb{255, 255, 255});  // outside: ignored
  const std::vector<uint8_t> png = EncodePng(img);
  REQUIRE(png.size() > 8);
  CHECK(png[1] == 'P');
  size_t pos = 8;
  std::vector<std::string> types;
  std::vector<uint8_t> idat;
  while (pos + 12 <= png.size()) {
    const uint32_t len = Get32(png, pos);
    const std::string type(png.begin() + static_cast<long>(pos) + 4, png.begin() + static_cast<long>(pos) + 8);
    types.push_back(type);
    const uLong crc = crc32(0L, png.data() + pos + 4, len + 4);
    CHECK(Get32(png, pos + 8 + len) == static_cast<uint32_t>(crc));
    if (type == "IHDR") {
      CHECK(Get32(png, pos + 8) == 5);
      CHECK(Get32(png, pos + 12) == 3);
    }
    if (type == "IDAT")
      idat.assign(png.begin() + static_cast<long>(pos) + 8, png.begin() + static_cast<long>(pos) + 8 + len);
    pos += 12 + len;
  }
  CHECK(pos == png.size());
  CHECK(types == std::vector<std::string>{"IHDR", "IDAT", "IEND"});
  std::vector<uint8_t> raw(3 * (1 + 5 * 3));
  uLongf raw_size = static_cast<uLongf>(raw.size());
  REQUIRE(uncompress(raw.data(), &raw_size, idat.data(), static_cast<uLong>(idat.size())) == Z_OK);
  REQUIRE(raw_size == raw.size());
  CHECK(raw[0] == 0);  // filter byte
  CHECK(raw[1] == 1);
  CHECK(raw[2 * 16 + 1 + 12] == 200);  // row 2, pixel 4, red
  CHECK(raw[2 * 16 + 1 + 14] == 50);
}

TEST_CASE("Depth pictures: near is brighter, holes are marked", "[image]") {
  DepthFrame f(3, 1, Intrinsics::KinectV1(320, 240));
  f.at(0, 0) = 1000;
  f.at(1, 0) = 3000;
  const RgbImage img = DepthToImage(f, 1000, 3000);
  CHECK(img.Get(0, 0).g > img.Get(1, 0).g);
  CHECK(img.Get(2, 0).b > img.Get(2, 0).r);
  Mask m(3, 1);
  m.at(0, 0) = 1;
  RgbImage over = img;
  OverlayMask(&over, m, Rgb{255, 0, 0}, Rgb{0, 255, 0});
  CHECK(over.Get(0, 0).g == 255);  // an edge pixel gets the outline colour
  CHECK(over.Get(1, 0).g == img.Get(1, 0).g);
  const RgbImage big = Enlarge(img, 2);
  CHECK(big.width == 6);
  CHECK(big.Get(1, 1).g == img.Get(0, 0).g);
}
