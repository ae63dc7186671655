// Writes small MATLAB v5 files with libmatio, for reader tests (the real recordings
// stay in ../shared/data; tests make their own).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace depthcap::testing {

enum class MatKind { kDouble, kInt32 };

// Writes variable `name` with dims rows x cols x frames (column-major `values`),
// zlib-compressed as the MSR files are. Returns false if libmatio fails.
bool WriteMat(const std::string& path, const std::string& name, size_t rows, size_t cols, size_t frames,
              const std::vector<double>& values, MatKind kind = MatKind::kDouble);

// A numeric variable written element by element, for files libmatio would not write
// (a data element that does not match the dimensions, a stored zlib stream).
struct CraftedVariable {
  std::string name = "depth";
  std::vector<int32_t> dims = {240, 320, 1};
  uint32_t array_class = 6;   // mxDOUBLE_CLASS
  uint32_t data_type = 9;     // of the real part: miDOUBLE; 4 = miUINT16, ...
  std::vector<uint8_t> data;  // the real part's bytes, little-endian
  // When set, the bytes after the name as they are, instead of the real part: a
  // non-numeric class's content (cells, field names and fields, characters).
  std::optional<std::vector<uint8_t>> body;
};

// One sub-element: tag (`type`, the data's size), data, padding to 8 bytes.
std::vector<uint8_t> SubElement(uint32_t type, const std::vector<uint8_t>& data);

enum class Compression { kNone, kStored, kDeflate };  // kStored: zlib level 0

// The bytes of a little-endian v5 file holding `var`: header, then one miMATRIX
// element, or one miCOMPRESSED element of it (a zlib stream; kStored keeps the values
// readable at known offsets).
std::vector<uint8_t> CraftMat(const CraftedVariable& var, Compression compression);

// Little-endian bytes of uint16 / double values.
std::vector<uint8_t> Uint16Bytes(const std::vector<uint16_t>& values);
std::vector<uint8_t> DoubleBytes(const std::vector<double>& values);

// Writes with libmatio, zlib-compressed (the char array plain), a file holding beside the depth variable
// (240 x 320 x 1 doubles, every value `depth`) one variable of each non-numeric class
// MSR-like files might carry: a char array, a 1 x 2 cell, a 1 x 3 struct of two
// fields and a 4 x 5 sparse matrix. Returns false if libmatio fails.
bool WriteMatWithExtras(const std::string& path, double depth);

// Writes `bytes` to `path`; false when it cannot.
bool WriteBytes(const std::string& path, const std::vector<uint8_t>& bytes);

// A fresh, empty folder under the system temp dir, unique per call.
std::string MakeTempDir();

}  // namespace depthcap::testing
