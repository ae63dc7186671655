// Fakenect dumps written from depth in mm and checked before fakenect reads them
// (platform/kinect/fakenect_dump.h).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "platform/kinect/fakenect_dump.h"

namespace depthcap::kinect {
namespace {

std::string TempDir(const std::string& name) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("depthcap-dump-" + name + "-" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  return dir;
}

DepthFrame Ramp(int offset) {
  DepthFrame f(kWidth, kHeight, Intrinsics::KinectV1(kWidth, kHeight));
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) f.at(u, v) = static_cast<uint16_t>(u == 0 ? 0 : 800 + 5 * u + offset);
  }
  return f;
}

std::vector<std::string> IndexLines(const std::string& dir) {
  std::ifstream in(dir + "/INDEX.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string WriteDump(const std::string& name, int frames) {
  const std::string dir = TempDir(name);
  Result<FakenectDumpWriter> w = FakenectDumpWriter::Create(dir);
  REQUIRE(w.ok());
  for (int i = 0; i < frames; ++i) REQUIRE(w->Add(Ramp(i)).ok());
  REQUIRE(w->Finish().ok());
  return dir;
}

TEST_CASE("a dump is INDEX.txt and one PGM per frame, named by time and the 60 MHz counter") {
  const std::string dir = WriteDump("layout", 6);
  const std::vector<std::string> lines = IndexLines(dir);
  REQUIRE(lines.size() == 6);
  uint32_t previous = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    char type = 0;
    double time = 0;
    unsigned stamp = 0;
    REQUIRE(std::sscanf(lines[k].c_str(), "%c-%lf-%u", &type, &time, &stamp) == 3);  // as fakenect parses it
    CHECK(type == 'd');
    CHECK(time == Approx(1700000000.0 + static_cast<double>(k) / 30.0).margin(1e-6));
    if (k > 0) CHECK(static_cast<uint32_t>(stamp - previous) == 2000000u);  // 1/30 s at 60 MHz, across the wrap
    previous = stamp;
    CHECK(lines[k].size() > 4);
    CHECK(lines[k].substr(lines[k].size() - 4) == ".pgm");
  }
  unsigned fifth = 0;
  std::sscanf(lines[4].c_str(), "%*c-%*f-%u", &fifth);
  CHECK(fifth == 0u);  // the counter wrapped at frame 4
  const Result<DumpSummary> summary = CheckFakenectDump(dir);
  REQUIRE(summary.ok());
  CHECK(summary->depth_frames == 6);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a depth file is the P5 header, then little-endian raw values from the inverse table") {
  const std::string dir = WriteDump("pixels", 1);
  const std::string file = dir + "/" + IndexLines(dir)[0];
  std::ifstream in(file, std::ios::binary);
  std::string header;
  std::getline(in, header);
  CHECK(header == "P5 640 480 65535");
  CHECK(std::filesystem::file_size(file) == header.size() + 1 + 640u * 480u * 2u);
  unsigned char first[4] = {};
  in.read(reinterpret_cast<char*>(first), 4);
  const RawToMmTable t = MakeRawToMmTable(DepthParameters::Nominal());
  CHECK((first[0] | first[1] << 8) == kRawNoReading);  // column 0 holds no depth
  CHECK((first[2] | first[3] << 8) == MmToRaw(t, 805));
  const Result<std::vector<uint16_t>> raw = ReadFakenectDepth(file);
  REQUIRE(raw.ok());
  const DepthFrame expected = Ramp(0);
  for (size_t i = 0; i < raw->size(); i += 997) {
    const uint16_t mm = expected.depth_mm[i];
    REQUIRE(std::abs(static_cast<int>(t[(*raw)[i]]) - mm) <= QuantisationErrorMm(t, mm));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the writer takes only 640x480 frames and a positive rate") {
  const std::string dir = TempDir("refuse");
  Result<FakenectDumpWriter> w = FakenectDumpWriter::Create(dir);
  REQUIRE(w.ok());
  const Status small = w->Add(DepthFrame(320, 240, Intrinsics::KinectV1(320, 240)));
  CHECK(small.code() == StatusCode::kInvalidArgument);
  CHECK(small.message().find("320x240") != std::string::npos);
  DumpOptions bad;
  bad.fps = 0;
  CHECK_FALSE(FakenectDumpWriter::Create(dir, bad).ok());
  std::filesystem::remove_all(dir);
}

// Everything fakenect would exit(1) on or read past, found first, naming the file.
TEST_CASE("a broken dump is refused with the file and what is wrong") {
  SECTION("no folder") {
    const Result<DumpSummary> r = CheckFakenectDump("/nonexistent/dump");
    CHECK(r.status().code() == StatusCode::kNotFound);
    CHECK(r.status().message().find("/nonexistent/dump") != std::string::npos);
  }
  const std::string dir = WriteDump("broken", 3);
  const std::vector<std::string> lines = IndexLines(dir);
  SECTION("no INDEX.txt") {
    std::filesystem::remove(dir + "/INDEX.txt");
    const Result<DumpSummary> r = CheckFakenectDump(dir);
    CHECK(r.status().code() == StatusCode::kNotFound);
    CHECK(r.status().message().find("INDEX.txt") != std::string::npos);
  }
  SECTION("a listed frame missing") {
    std::filesystem::remove(dir + "/" + lines[1]);
    const Result<DumpSummary> r = CheckFakenectDump(dir);
    CHECK(r.status().code() == StatusCode::kNotFound);
    CHECK(r.status().message().find(lines[1]) != std::string::npos);
  }
  SECTION("a truncated frame") {
    std::filesystem::resize_file(dir + "/" + lines[2], 5000);
    const Result<DumpSummary> r = CheckFakenectDump(dir);
    CHECK(r.status().code() == StatusCode::kCorruption);
    CHECK(r.status().message().find(lines[2]) != std::string::npos);
    CHECK(r.status().message().find("5000 bytes") != std::string::npos);
  }
  SECTION("a frame without its header line") {
    std::ofstream(dir + "/" + lines[0], std::ios::binary | std::ios::trunc) << std::string(700000, 'x');
    const Result<DumpSummary> r = CheckFakenectDump(dir);
    CHECK(r.status().code() == StatusCode::kCorruption);
    CHECK(r.status().message().find("header") != std::string::npos);
  }
  SECTION("a line that is not TYPE-TIME-TIMESTAMP") {
    std::ofstream(dir + "/INDEX.txt", std::ios::app) << "notes.txt\n";
    const Result<DumpSummary> r = CheckFakenectDump(dir);
    CHECK(r.status().code() == StatusCode::kCorruption);
    CHECK(r.status().message().find("line 4 'notes.txt'") != std::string::npos);
  }
  SECTION("an empty line ends the dump, as in fakenect") {
    std::ofstream(dir + "/INDEX.txt", std::ios::app) << "\nd-1-2.pgm\n";
    const Result<DumpSummary> r = CheckFakenectDump(dir);
    REQUIRE(r.ok());
    CHECK(r->depth_frames == 3);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace depthcap::kinect
