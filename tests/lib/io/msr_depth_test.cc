#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "lib/io/file_bytes.h"
#include "lib/io/msr_action3d.h"
#include "lib/io/recording.h"
#include "tests/support/mat_writer.h"

using namespace depthcap;
using depthcap::testing::MakeTempDir;
using depthcap::testing::WriteMat;

namespace {

// A column-major 240 x 320 x frames volume in MSR units with a block "person" whose
// depth encodes its frame, so frame order and orientation can be checked.
std::vector<double> MakeVolume(size_t frames) {
  std::vector<double> v(240 * 320 * frames, 0.0);
  for (size_t t = 0; t < frames; ++t) {
    for (size_t c = 100; c < 140; ++c) {
      for (size_t r = 50; r < 200; ++r) v[t * 240 * 320 + c * 240 + r] = 500.0 + static_cast<double>(t);
    }
  }
  v[0] = 194.0;  // row 0, column 0 of frame 0: exactly one metre
  return v;
}

void Truncate(const std::string& path, size_t keep) {
  std::vector<uint8_t> bytes = *ReadFileBytes(path);
  bytes.resize(keep);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

TEST_CASE("MSR depth: a valid file reads as frames in mm", "[io]") {
  const std::string path = MakeTempDir() + "/a01_s01_e01_sdepth.mat";
  REQUIRE(WriteMat(path, "depth", 240, 320, 3, MakeVolume(3)));
  Result<DepthSequence> seq = ReadMsrDepth(path);
  REQUIRE(seq.ok());
  REQUIRE(seq->frames.size() == 3);
  CHECK(seq->fps == 15.0);
  const DepthFrame& f0 = seq->frames[0];
  CHECK(f0.width == 320);
  CHECK(f0.height == 240);
  CHECK(f0.at(0, 0) == 1000);                                   // 194 units = 1 m
  CHECK(f0.at(120, 100) == std::lround(500 * 1000.0 / 194.0));  // column 120 = u, row 100 = v
  CHECK(seq->frames[2].at(120, 100) == std::lround(502 * 1000.0 / 194.0));
  CHECK(f0.at(20, 100) == 0);
  CHECK(seq->frames[1].frame_number == 1);
  CHECK(seq->frames[1].capture_time_us == 66667);
  CHECK(f0.intrinsics.fx == 285.0);
}

TEST_CASE("MSR depth: a truncated file is refused with the offending sizes", "[io]") {
  const std::string path = MakeTempDir() + "/cut.mat";
  REQUIRE(WriteMat(path, "depth", 240, 320, 4, MakeVolume(4)));
  const size_t full = std::filesystem::file_size(path);
  for (size_t keep : {size_t{0}, size_t{100}, size_t{130}, size_t{3000}, full - 1}) {
    Truncate(path, keep);
    Result<DepthSequence> seq = ReadMsrDepth(path);
    INFO("kept " << keep << " of " << full << " bytes: " << seq.status().ToString());
    REQUIRE_FALSE(seq.ok());
    CHECK(seq.status().code() == StatusCode::kCorruption);
    CHECK(seq.status().message().find(path) == 0);
    REQUIRE(WriteMat(path, "depth", 240, 320, 4, MakeVolume(4)));
  }
}

TEST_CASE("MSR depth: wrong type, shape, name or content is refused", "[io]") {
  const std::string dir = MakeTempDir();
  SECTION("int32 instead of double") {
    REQUIRE(WriteMat(dir + "/i.mat", "depth", 240, 320, 2, MakeVolume(2), depthcap::testing::MatKind::kInt32));
    Result<DepthSequence> seq = ReadMsrDepth(dir + "/i.mat");
    REQUIRE_FALSE(seq.ok());
    CHECK(seq.status().message().find("not a real double array") != std::string::npos);
  }
  SECTION("wrong frame size") {
    REQUIRE(WriteMat(dir + "/s.mat", "depth", 120, 640, 2, MakeVolume(2)));
    Result<DepthSequence> seq = ReadMsrDepth(dir + "/s.mat");
    REQUIRE_FALSE(seq.ok());
    CHECK(seq.status().message().find("expected 240 x 320") != std::string::npos);
  }
  SECTION("no variable named depth") {
    REQUIRE(WriteMat(dir + "/n.mat", "frames", 240, 320, 1, MakeVolume(1)));
    CHECK_FALSE(ReadMsrDepth(dir + "/n.mat").ok());
  }
  SECTION("negative and non-finite values") {
    std::vector<double> v = MakeVolume(1);
    v[5] = -3.0;
    REQUIRE(WriteMat(dir + "/neg.mat", "depth", 240, 320, 1, v));
    Result<DepthSequence> seq = ReadMsrDepth(dir + "/neg.mat");
    REQUIRE_FALSE(seq.ok());
    CHECK(seq.status().message().find("not a depth") != std::string::npos);
  }
  SECTION("not a MATLAB file") {
    std::ofstream(dir + "/t.mat") << std::string(400, 'x');
    Result<DepthSequence> seq = ReadMsrDepth(dir + "/t.mat");
    REQUIRE_FALSE(seq.ok());
    CHECK(seq.status().message().find("not a MATLAB v5 file") != std::string::npos);
  }
  SECTION("missing file") {
    Result<DepthSequence> seq = ReadMsrDepth(dir + "/absent.mat");
    REQUIRE_FALSE(seq.ok());
    CHECK(seq.status().code() == StatusCode::kNotFound);
  }
  SECTION("a folder") { CHECK(ReadMsrDepth(dir).status().code() == StatusCode::kIOError); }
}

TEST_CASE("Recordings open by kind", "[io]") {
  const std::string dir = MakeTempDir();
  REQUIRE(WriteMat(dir + "/x.mat", "depth", 240, 320, 2, MakeVolume(2)));
  Result<DepthSequence> mat = ReadRecording(dir + "/x.mat");
  REQUIRE(mat.ok());
  CHECK(mat->frames.size() == 2);
  CHECK(ReadRecording(dir + "/x.oni").status().code() == StatusCode::kNotFound);
  std::ofstream(dir + "/y.png") << "png";
  CHECK(ReadRecording(dir + "/y.png").status().code() == StatusCode::kNotSupported);
  CHECK(ReadRecording(dir).status().code() == StatusCode::kNotFound);  // no .u16 inside
}
