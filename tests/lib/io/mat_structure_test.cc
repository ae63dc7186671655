// The MATLAB v5 checks that libmatio does not make: a data element that does not
// match the dimensions, a non-numeric variable whose dimensions its content cannot
// back, and a corrupted or mis-sized zlib stream (crafted files, and a real MSR file
// with one bit flipped, skipped where ../shared/data is absent).
#include <zlib.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "lib/io/file_bytes.h"
#include "lib/io/mat_structure.h"
#include "lib/io/msr_action3d.h"
#include "lib/io/recording.h"
#include "tests/support/mat_writer.h"
#include "tests/support/shared_data.h"

using namespace depthcap;
using depthcap::testing::Compression;
using depthcap::testing::CraftedVariable;
using depthcap::testing::CraftMat;
using depthcap::testing::MakeTempDir;
using depthcap::testing::SubElement;
using depthcap::testing::Uint16Bytes;
using depthcap::testing::WriteBytes;

namespace {

constexpr size_t kPlane = 240 * 320;

// A 240 x 320 x 1 uint16 depth variable holding `stored` values (500 MSR units each).
CraftedVariable Uint16Depth(size_t stored) {
  CraftedVariable var;
  var.data_type = 4;  // miUINT16
  var.data = Uint16Bytes(std::vector<uint16_t>(stored, 500));
  return var;
}

Result<DepthSequence> ReadCrafted(const std::string& path, const std::vector<uint8_t>& bytes) {
  REQUIRE(WriteBytes(path, bytes));
  return ReadMsrDepth(path);
}

void RequireCorruption(const Result<DepthSequence>& seq, const std::string& path, const std::string& words) {
  INFO(seq.status().ToString());
  REQUIRE_FALSE(seq.ok());
  CHECK(seq.status().code() == StatusCode::kCorruption);
  CHECK(seq.status().message().find(path) == 0);
  CHECK(seq.status().message().find(words) != std::string::npos);
}

// The declared size of the file's first element (bytes 132-135, little-endian).
uint32_t ElementSize(const std::vector<uint8_t>& b) {
  return static_cast<uint32_t>(b[132] | b[133] << 8 | b[134] << 16 | b[135] << 24);
}
void SetElementSize(std::vector<uint8_t>* b, uint32_t size) {
  for (size_t i = 0; i < 4; ++i) (*b)[132 + i] = static_cast<uint8_t>(size >> (8 * i));
}

std::vector<uint8_t> FlipBit(std::vector<uint8_t> bytes, size_t at) {
  bytes.at(at) ^= 0x10;
  return bytes;
}

}  // namespace

TEST_CASE("MAT check: crafted files of the right size read, plain and compressed", "[io]") {
  const std::string path = MakeTempDir() + "/full.mat";
  for (Compression c : {Compression::kNone, Compression::kStored, Compression::kDeflate}) {
    Result<DepthSequence> seq = ReadCrafted(path, CraftMat(Uint16Depth(kPlane), c));
    INFO(seq.status().ToString());
    REQUIRE(seq.ok());
    REQUIRE(seq->frames.size() == 1);
    CHECK(seq->frames[0].at(319, 239) == std::lround(500 * 1000.0 / 194.0));
  }
}

TEST_CASE("MAT check: a data element shorter than the dimensions is refused with the counts", "[io]") {
  const std::string path = MakeTempDir() + "/short.mat";
  for (Compression c : {Compression::kNone, Compression::kDeflate}) {
    RequireCorruption(ReadCrafted(path, CraftMat(Uint16Depth(500), c)), path,
                      "variable 'depth' is 240 x 320 x 1 (76800 values), but its real part holds 1000 bytes "
                      "(500 uint16 values)");
  }
}

TEST_CASE("MAT check: a data element longer than the dimensions is refused", "[io]") {
  const std::string path = MakeTempDir() + "/long.mat";
  for (Compression c : {Compression::kNone, Compression::kDeflate}) {
    RequireCorruption(ReadCrafted(path, CraftMat(Uint16Depth(kPlane + 4), c)), path, "76804 uint16 values");
  }
}

TEST_CASE("MAT check: a corrupted zlib stream is refused, not read as other pixels", "[io]") {
  const std::string dir = MakeTempDir();
  SECTION("a flipped bit in the stored values") {
    // A stored (level 0) stream still inflates after the flip, to a different value:
    // only the adler32 check tells. The values start after the file header (128),
    // the element tag (8), the zlib header (2), the stored block's header (5) and the
    // matrix's head (72: its tag, flags, dimensions, name and the data's tag).
    const std::vector<uint8_t> good = CraftMat(Uint16Depth(kPlane), Compression::kStored);
    const std::string path = dir + "/flipped.mat";
    RequireCorruption(ReadCrafted(path, FlipBit(good, 128 + 8 + 2 + 5 + 72 + 1001)), path, "incorrect data check");
  }
  SECTION("a flipped bit in the adler32 of a file libmatio wrote") {
    const std::string path = dir + "/adler.mat";
    REQUIRE(depthcap::testing::WriteMat(path, "depth", 240, 320, 1, std::vector<double>(kPlane, 400.0)));
    const std::vector<uint8_t> good = *ReadFileBytes(path);
    REQUIRE(ReadMsrDepth(path).ok());
    RequireCorruption(ReadCrafted(path, FlipBit(good, good.size() - 2)), path, "incorrect data check");
  }
}

TEST_CASE("MAT check: a compressed element must inflate to exactly its matrix", "[io]") {
  const std::string dir = MakeTempDir();
  const std::vector<uint8_t> good = CraftMat(Uint16Depth(kPlane), Compression::kDeflate);
  SECTION("the element ends before its zlib stream") {
    std::vector<uint8_t> cut = good;
    cut.resize(cut.size() - 3);
    SetElementSize(&cut, ElementSize(good) - 3);
    const std::string path = dir + "/cut.mat";
    RequireCorruption(ReadCrafted(path, cut), path, "zlib stream is cut short");
  }
  SECTION("bytes after the end of the zlib stream") {
    std::vector<uint8_t> longer = good;
    longer.insert(longer.end(), {1, 2, 3});
    SetElementSize(&longer, ElementSize(good) + 3);
    const std::string path = dir + "/trailing.mat";
    RequireCorruption(ReadCrafted(path, longer), path, "3 bytes follow the end of its zlib stream");
  }
}

TEST_CASE("MAT check: a zlib stream that inflates to more than its matrix is refused", "[io]") {
  // The plain file's matrix element, 8 bytes more, deflated into a compressed element.
  const std::vector<uint8_t> plain = CraftMat(Uint16Depth(kPlane), Compression::kNone);
  std::vector<uint8_t> matrix(plain.begin() + 128, plain.end());
  matrix.resize(matrix.size() + 8, 0);
  uLongf packed_size = compressBound(static_cast<uLong>(matrix.size()));
  std::vector<uint8_t> packed(packed_size);
  REQUIRE(compress2(packed.data(), &packed_size, matrix.data(), static_cast<uLong>(matrix.size()), 6) == Z_OK);
  packed.resize(packed_size);
  std::vector<uint8_t> file(136 + packed.size());
  std::copy(plain.begin(), plain.begin() + 136, file.begin());
  std::copy(packed.begin(), packed.end(), file.begin() + 136);
  file[128] = 15;  // miCOMPRESSED
  SetElementSize(&file, static_cast<uint32_t>(packed.size()));
  const std::string path = MakeTempDir() + "/more.mat";
  RequireCorruption(ReadCrafted(path, file), path,
                    "inflates to " + std::to_string(matrix.size()) + " bytes, but its matrix tag declares " +
                        std::to_string(matrix.size() - 8));
}

namespace {

// A variable of a non-numeric class: `dims`, then `body` after its name.
CraftedVariable NonNumeric(uint32_t array_class, std::vector<int32_t> dims, std::vector<uint8_t> body) {
  CraftedVariable var;
  var.array_class = array_class;
  var.dims = std::move(dims);
  var.body = std::move(body);
  return var;
}

std::vector<uint8_t> Concat(std::vector<uint8_t> a, const std::vector<uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A struct's field name length (one int32) and its names, `length` bytes each.
std::vector<uint8_t> FieldNames(int32_t length, const std::string& names) {
  std::vector<uint8_t> len(4);
  for (size_t i = 0; i < 4; ++i) len[i] = static_cast<uint8_t>(static_cast<uint32_t>(length) >> (8 * i));
  return Concat(SubElement(5, len), SubElement(1, std::vector<uint8_t>(names.begin(), names.end())));
}

}  // namespace

TEST_CASE("MAT check: a non-numeric variable's dimensions must fit its content", "[io]") {
  // Each declares 65536 x 65536 of something in a file of a few hundred bytes: a
  // reader that believed the dimensions would ask for gigabytes (a pointer per cell,
  // per field, a byte per character) before reading any content.
  const std::string path = MakeTempDir() + "/huge.mat";
  const std::vector<int32_t> huge = {65536, 65536};
  const std::vector<uint8_t> one_cell = SubElement(14, {});  // an empty matrix element
  const std::string subject("subject\0", 8);                 // one field name of 8 bytes
  struct Case {
    const char* what;
    CraftedVariable var;
    std::string words;
  };
  const std::vector<Case> cases = {
      {"cells", NonNumeric(1, huge, one_cell), "(4294967296 cells), but its matrix has 8 bytes left for them"},
      {"struct", NonNumeric(2, huge, FieldNames(8, subject)), "(4294967296 fields in all)"},
      {"object", NonNumeric(3, huge, Concat(SubElement(1, {'c'}), FieldNames(8, subject))),
       "(4294967296 fields in all)"},
      {"char", NonNumeric(4, huge, SubElement(16, {'a', 'b'})), "(4294967296 characters)"},
      {"sparse", NonNumeric(5, {4, 1 << 30}, SubElement(5, {0, 0, 0, 0})), "(1073741825 column index values)"},
  };
  for (const Case& c : cases) {
    for (Compression compression : {Compression::kNone, Compression::kDeflate}) {
      INFO(c.what << (compression == Compression::kNone ? ", plain" : ", compressed"));
      RequireCorruption(ReadCrafted(path, CraftMat(c.var, compression)), path, c.words);
    }
  }
}

TEST_CASE("MAT check: a sparse matrix's part or a char's data declaring more than the file holds is refused", "[io]") {
  // Found by fuzzing: a 2 x 3 sparse variable whose row index tag (miDOUBLE) declares
  // 4,278,190,128 bytes; libmatio allocated them before reading.
  const std::string path = MakeTempDir() + "/sparse.mat";
  std::vector<uint8_t> body = {9, 0, 0, 0, 0x30, 0, 0, 0xff};
  body.resize(body.size() + 16, 0);
  for (Compression compression : {Compression::kNone, Compression::kDeflate}) {
    INFO((compression == Compression::kNone ? "plain" : "compressed"));
    RequireCorruption(ReadCrafted(path, CraftMat(NonNumeric(5, {2, 3}, body), compression)), path,
                      "the row index declares 4278190128 bytes, but only 16 of the matrix are left");
  }
  // And a 2 x 3 char variable whose characters' tag declares 4,026,531,840 bytes.
  std::vector<uint8_t> chars = {9, 0, 0, 0, 0, 0, 0, 0xf0};
  chars.resize(chars.size() + 16, 0);
  RequireCorruption(ReadCrafted(path, CraftMat(NonNumeric(4, {2, 3}, chars), Compression::kNone)), path,
                    "the character data declares 4026531840 bytes, but only 16 of the matrix are left");
}

TEST_CASE("MAT check: a struct whose field names do not divide by their length is refused", "[io]") {
  const std::string path = MakeTempDir() + "/fields.mat";
  RequireCorruption(ReadCrafted(path, CraftMat(NonNumeric(2, {1, 1}, FieldNames(8, "abc")), Compression::kNone)), path,
                    "the field names are not int8 names of 8 bytes each");
  RequireCorruption(ReadCrafted(path, CraftMat(NonNumeric(2, {1, 1}, FieldNames(0, "")), Compression::kNone)), path,
                    "the field name length is 0");
}

TEST_CASE("MAT check: chars, cells, structs and sparse matrices libmatio writes pass beside the depth", "[io]") {
  const std::string path = MakeTempDir() + "/extras.mat";
  REQUIRE(depthcap::testing::WriteMatWithExtras(path, 400.0));
  const Result<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  REQUIRE(bytes.ok());
  const Status check = CheckMatV5Structure(path, *bytes);
  INFO(check.ToString());
  CHECK(check.ok());
  const Result<DepthSequence> seq = ReadMsrDepth(path);
  INFO(seq.status().ToString());
  REQUIRE(seq.ok());
  REQUIRE(seq->frames.size() == 1);
  CHECK(seq->frames[0].at(0, 0) == std::lround(400 * 1000.0 / 194.0));
}

TEST_CASE("MAT check: a real MSR file with one bit flipped in its zlib stream is refused", "[io][data]") {
  const std::string depth = depthcap::testing::SharedDataOrSkip("msr-action3d") + "/depth";
  const std::string real = depth + "/a01_s01_e01_sdepth.mat";
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(real);
  REQUIRE(bytes.ok());
  REQUIRE(bytes->size() > 60001);
  REQUIRE(CheckMatV5Structure(real, *bytes).ok());
  const std::string path = MakeTempDir() + "/a01_s01_e01_sdepth.mat";
  RequireCorruption(ReadCrafted(path, FlipBit(*bytes, 60000)), path, "incorrect data check");
  CHECK(ReadRecording(path).status().message().find("incorrect data check") != std::string::npos);
}
