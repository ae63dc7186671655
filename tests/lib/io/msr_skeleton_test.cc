#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lib/io/msr_action3d.h"
#include "tests/support/mat_writer.h"

using namespace depthcap;
using depthcap::testing::MakeTempDir;

namespace {
std::string WriteText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string SkeletonText(int frames) {
  std::string s;
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < 20; ++j) {
      s += std::to_string(0.01 * j) + " " + std::to_string(-0.02 * j) + " " + std::to_string(2.5 + 0.001 * f) +
           " 1.000000\n";
    }
  }
  return s;
}
}  // namespace

TEST_CASE("MSR skeletons: frames of 20 joints in metres", "[io]") {
  const std::string dir = MakeTempDir();
  Result<std::vector<MsrSkeleton>> s = ReadMsrSkeletons(WriteText(dir, "s.txt", SkeletonText(3)));
  REQUIRE(s.ok());
  REQUIRE(s->size() == 3);
  CHECK((*s)[2][19].x == Approx(0.19));
  CHECK((*s)[2][19].y == Approx(-0.38));
  CHECK((*s)[2][0].z == Approx(2.502));
  // CRLF line ends and blank lines are accepted.
  std::string crlf = SkeletonText(1);
  for (size_t p = crlf.find('\n'); p != std::string::npos; p = crlf.find('\n', p + 2)) crlf.insert(p, "\r");
  CHECK(ReadMsrSkeletons(WriteText(dir, "crlf.txt", crlf + "\n\n")).ok());
}

TEST_CASE("MSR skeletons: bad files are refused with the line", "[io]") {
  const std::string dir = MakeTempDir();
  std::string text = SkeletonText(2);
  SECTION("a partial frame") {
    text.resize(text.rfind('\n', text.size() - 2) + 1);  // drop the last joint line
    Result<std::vector<MsrSkeleton>> s = ReadMsrSkeletons(WriteText(dir, "p.txt", text));
    REQUIRE_FALSE(s.ok());
    CHECK(s.status().message().find("19 of 20 joints") != std::string::npos);
  }
  SECTION("a word among the numbers") {
    text.replace(text.find("2.500"), 5, "depth");
    Result<std::vector<MsrSkeleton>> s = ReadMsrSkeletons(WriteText(dir, "w.txt", text));
    REQUIRE_FALSE(s.ok());
    CHECK(s.status().message().find("w.txt:1:") != std::string::npos);
  }
  SECTION("too many numbers on a line") {
    text.insert(text.find('\n'), " 7");
    CHECK_FALSE(ReadMsrSkeletons(WriteText(dir, "m.txt", text)).ok());
  }
  SECTION("empty") { CHECK_FALSE(ReadMsrSkeletons(WriteText(dir, "e.txt", "")).ok()); }
  SECTION("binary junk: named by file and line, its bytes escaped, never raw") {
    Result<std::vector<MsrSkeleton>> s =
        ReadMsrSkeletons(WriteText(dir, "b.txt", std::string("\x01\x02\xff\x00z\\", 6)));
    REQUIRE_FALSE(s.ok());
    const std::string m = s.status().message();
    CHECK(m.find("b.txt:1:") != std::string::npos);
    CHECK(m.find("found '\\x01\\x02\\xff\\x00z\\x5c'") != std::string::npos);
    CHECK(std::none_of(m.begin(), m.end(), [](unsigned char c) { return c < 0x20 || c >= 0x7f; }));
  }
}

TEST_CASE("MSR joints map onto the 15 joints in mm", "[io]") {
  MsrSkeleton msr{};
  for (size_t j = 0; j < 20; ++j) msr[j] = MsrJoint{0.01f * static_cast<float>(j), 0.1f, 2.0f, 1.0f};
  const Skeleton s = MsrToSkeleton(msr, Intrinsics::KinectV1(320, 240));
  CHECK(s[Joint::kHead].position.x == Approx(190.0));       // joint 20
  CHECK(s[Joint::kRightHand].position.x == Approx(120.0));  // joint 13
  CHECK(s[Joint::kLeftFoot].position.x == Approx(170.0));   // joint 18
  CHECK(s[Joint::kTorso].position.x == Approx(30.0));       // joint 4, spine
  CHECK(s[Joint::kHead].position.z == Approx(2000.0));
  CHECK(s[Joint::kHead].pixel.u == Approx(160.0 + 285.0 * 0.19 / 2.0));
}

TEST_CASE("MSR dataset listing pairs depth and skeleton files", "[io]") {
  const std::string dir = MakeTempDir();
  std::filesystem::create_directories(dir + "/depth");
  std::filesystem::create_directories(dir + "/skeleton");
  for (const char* n : {"a02_s01_e01", "a01_s03_e02", "a01_s01_e01"}) {
    WriteText(dir + "/depth", std::string(n) + "_sdepth.mat", "x");
    WriteText(dir + "/skeleton", std::string(n) + "_skeleton3D.txt", "x");
  }
  WriteText(dir + "/skeleton", "a05_s01_e01_skeleton3D.txt", "x");  // no depth file
  WriteText(dir + "/depth", "notes.txt", "x");
  Result<std::vector<MsrSequence>> list = ListMsrSequences(dir);
  REQUIRE(list.ok());
  REQUIRE(list->size() == 3);
  CHECK((*list)[0].name() == "a01_s01_e01");
  CHECK((*list)[1].name() == "a01_s03_e02");
  CHECK((*list)[2].action == 2);
  CHECK(ListMsrSequences(dir + "/depth").status().code() == StatusCode::kNotFound);
  CHECK(std::string(MsrActionName(5)) == "forward punch");
}

TEST_CASE("MSR dataset listing by subject", "[io]") {
  const std::string dir = MakeTempDir();
  std::filesystem::create_directories(dir + "/depth");
  std::filesystem::create_directories(dir + "/skeleton");
  for (const char* n : {"a01_s01_e01", "a01_s02_e01", "a02_s03_e01"}) {
    WriteText(dir + "/depth", std::string(n) + "_sdepth.mat", "x");
    WriteText(dir + "/skeleton", std::string(n) + "_skeleton3D.txt", "x");
  }
  CHECK(ListMsrSequences(dir, {})->size() == 3);
  Result<std::vector<MsrSequence>> some = ListMsrSequences(dir, {1, 3});
  REQUIRE(some.ok());
  REQUIRE(some->size() == 2);
  CHECK((*some)[0].subject == 1);
  CHECK((*some)[1].subject == 3);
  CHECK(ListMsrSequences(dir, {7}).status().code() == StatusCode::kNotFound);
}
