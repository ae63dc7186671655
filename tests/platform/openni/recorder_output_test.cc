// What `depthcap record` does to its output path: a recording replaces an existing
// file only when it is complete; a failed one (a source whose record is broken, a full
// disk) leaves the old file byte for byte and no temporary file; a directory at the
// path is refused and left alone.
#include <catch2/catch.hpp>

#include <sys/mount.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lib/io/file_bytes.h"
#include "platform/openni/frame_source.h"
#include "platform/openni/recorder.h"
#include "tests/platform/openni/test_recordings.h"
#include "tests/support/mat_writer.h"

namespace depthcap {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kNewDataRecord = 10;  // OpenNI2 .oni record type of a frame

void WriteBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

uint32_t U32At(const std::vector<uint8_t>& b, size_t at) {
  return static_cast<uint32_t>(b[at]) | static_cast<uint32_t>(b[at + 1]) << 8 | static_cast<uint32_t>(b[at + 2]) << 16 |
         static_cast<uint32_t>(b[at + 3]) << 24;
}

// A copy of the .oni at `from` whose `n`th frame record claims a payload of
// 0x7fffffff bytes. An .oni is a file header, then records "NIR\0", type, node,
// size of the header and fields, size of the payload (u32 LE each), ...
void BreakFrameRecord(const std::string& from, const std::string& to, int n) {
  std::vector<uint8_t> b = *ReadFileBytes(from);
  const uint8_t magic[4] = {'N', 'I', 'R', 0};
  size_t at = 0;
  while (at + 4 <= b.size() && std::memcmp(&b[at], magic, 4) != 0) ++at;
  int frames = 0;
  while (at + 28 <= b.size() && std::memcmp(&b[at], magic, 4) == 0) {
    if (U32At(b, at + 4) == kNewDataRecord && frames++ == n) {
      for (int i = 0; i < 4; ++i) b[at + 16 + i] = i < 3 ? 0xff : 0x7f;
      WriteBytes(to, b);
      return;
    }
    at += U32At(b, at + 12) + U32At(b, at + 16);
  }
  FAIL("no frame record " << n << " in " << from << " (" << frames << " frames)");
}

std::string RecordGenerated(const std::string& out, int frames) {
  RecordRequest request;
  request.uri = testing::RawUri(testing::WriteGeneratedFrames(3), "&fps=30");
  request.output_path = out;
  request.frames = frames;
  Result<RecordReport> r = RecordOni(request);
  INFO(r.status().ToString());
  REQUIRE(r.ok());
  return out;
}

// The names in `dir` other than `keep` (temporary files left behind).
std::vector<std::string> OthersIn(const std::string& dir, const std::string& keep) {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  }
  return out;
}

const std::vector<uint8_t> kOldBytes = {'o', 'l', 'd', ' ', 'f', 'i', 'l', 'e'};

TEST_CASE("a recording that fails leaves the existing output file as it was, and no temporary file") {
  const std::string sources = testing::MakeTempDir();
  const std::string good = RecordGenerated(sources + "/source.oni", 20);
  const std::string broken = sources + "/broken.oni";
  BreakFrameRecord(good, broken, 8);
  const std::string dir = testing::MakeTempDir();
  const std::string out = dir + "/keep.oni";
  WriteBytes(out, kOldBytes);
  RecordRequest request;
  request.uri = broken;
  request.output_path = out;
  request.frames = 20;
  request.timeout_ms = 1000;
  Result<RecordReport> r = RecordOni(request);
  REQUIRE_FALSE(r.ok());
  INFO(r.status().ToString());
  CHECK_THAT(r.status().message(), Catch::Contains("no frame within 1000 ms"));
  CHECK(*ReadFileBytes(out) == kOldBytes);
  CHECK(OthersIn(dir, "keep.oni").empty());
}

TEST_CASE("a complete recording replaces the existing output file") {
  const std::string dir = testing::MakeTempDir();
  const std::string out = dir + "/keep.oni";
  WriteBytes(out, kOldBytes);
  RecordGenerated(out, 6);
  CHECK(OthersIn(dir, "keep.oni").empty());
  auto player = OpenNiFrameSource::Open(out);
  REQUIRE(player.ok());
  CHECK((*player)->info().frame_count >= 6);
}

TEST_CASE("an output path that is a directory is refused, and the directory stays") {
  const std::string dir = testing::MakeTempDir();
  const std::string out = dir + "/out.oni";
  fs::create_directory(out);
  RecordRequest request;
  request.uri = testing::RawUri(testing::WriteGeneratedFrames(2), "&fps=30");
  request.output_path = out;
  request.frames = 3;
  Result<RecordReport> r = RecordOni(request);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().code() == StatusCode::kInvalidArgument);
  CHECK_THAT(r.status().message(), Catch::Contains(out) && Catch::Contains("is a directory"));
  CHECK(fs::is_directory(out));
  CHECK(fs::is_empty(out));
  CHECK(OthersIn(dir, "out.oni").empty());
}

// A 64 KiB tmpfs holds the old file and a few frames at most: the disk fills up while
// recording. Mounting needs root (the CI machine runs as root); elsewhere: skipped.
TEST_CASE("a recording onto a full disk leaves the existing output file as it was") {
  const std::string dir = testing::MakeTempDir() + "/small";
  fs::create_directory(dir);
  if (::geteuid() != 0 || ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    std::printf("SKIPPED: cannot mount a small tmpfs here (needs root): %s\n", std::strerror(errno));
    std::_Exit(77);
  }
  const std::string out = dir + "/keep.oni";
  WriteBytes(out, kOldBytes);
  RecordRequest request;
  request.uri = testing::RawUri(testing::WriteGeneratedFrames(3), "&fps=30");
  request.output_path = out;
  request.frames = 30;
  request.timeout_ms = 1000;
  Result<RecordReport> r = RecordOni(request);
  const std::vector<uint8_t> after = *ReadFileBytes(out);
  const std::vector<std::string> others = OthersIn(dir, "keep.oni");
  ::umount2(dir.c_str(), MNT_DETACH);
  CHECK_FALSE(r.ok());
  INFO(r.status().ToString());
  CHECK(after == kOldBytes);
  CHECK(others.empty());
}

}  // namespace
}  // namespace depthcap
