#include <catch2/catch.hpp>

#include <fstream>

#include "lib/io/raw_u16.h"
#include "lib/io/recording.h"
#include "tests/support/mat_writer.h"

using namespace depthcap;

TEST_CASE("Raw u16 frames: little-endian mm, exact size", "[io]") {
  const std::string dir = depthcap::testing::MakeTempDir();
  std::string bytes(4 * 3 * 2, '\0');
  bytes[2 * 5] = '\x34';  // pixel 5 (u=1, v=1) = 0x1234 = 4660 mm
  bytes[2 * 5 + 1] = '\x12';
  std::ofstream(dir + "/f.u16", std::ios::binary) << bytes;
  Result<DepthFrame> f = ReadRawU16(dir + "/f.u16", 4, 3);
  REQUIRE(f.ok());
  CHECK(f->at(1, 1) == 4660);
  CHECK(f->at(0, 0) == 0);

  Result<DepthFrame> wrong = ReadRawU16(dir + "/f.u16", 640, 480);
  REQUIRE_FALSE(wrong.ok());
  CHECK(wrong.status().message().find("expected 614400 bytes") != std::string::npos);
  CHECK(wrong.status().message().find("found 24") != std::string::npos);
  CHECK(ReadRawU16(dir + "/f.u16", 0, 3).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("Raw frame folders: the size follows from the byte count", "[io]") {
  const std::string dir = depthcap::testing::MakeTempDir();
  for (int i = 0; i < 3; ++i) {
    std::string bytes(320 * 240 * 2, '\0');
    bytes[0] = static_cast<char>(i + 1);
    std::ofstream(dir + "/frame-0000" + std::to_string(i) + ".u16", std::ios::binary) << bytes;
  }
  Result<DepthSequence> seq = ReadRecording(dir);
  REQUIRE(seq.ok());
  REQUIRE(seq->frames.size() == 3);
  CHECK(seq->frames[0].width == 320);
  CHECK(seq->frames[2].at(0, 0) == 3);  // name order
  CHECK(seq->frames[2].frame_number == 2);
  std::ofstream(dir + "/frame-00003.u16", std::ios::binary) << std::string(1000, '\0');
  Result<DepthSequence> bad = ReadRecording(dir);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("frame-00003.u16") != std::string::npos);
}
