// Inside lib/io: the check of one MATLAB v5 matrix element (miMATRIX), read in order
// from a byte stream, so the same walk serves plain elements (bytes in memory) and
// compressed ones (bytes as zlib inflates them, never held whole).
//
// What is checked, per the MAT-file format (MathWorks, "MAT-File Format", v5):
// the array flags, the dimensions (non-negative, their product not overflowing), the
// name, and for numeric classes the real (and imaginary) part: a numeric data type
// whose byte count is exactly the product of the dimensions times its element size.
// Every sub-element must lie inside the matrix's declared size. Other classes (cell,
// struct, object, char, sparse) are checked up to what their dimensions make a reader
// allocate: their content must have room for it (8 bytes or more per cell and per field
// of every struct element, a byte per character, 4 per entry of a sparse matrix's
// column index), so a small file cannot ask for gigabytes; the character data's tag and
// a sparse matrix's parts' tags (row index, column index, values), from which a
// reader sizes them, must declare no more than the matrix holds. The matrices nested
// in cells and structs are not walked.
#pragma once

#include <cstdint>
#include <string>

#include "lib/core/status.h"

namespace depthcap::mat_internal {

// Bytes in file order. Read and Skip return false when fewer than n bytes remain
// (or the source failed; the owner of the stream knows why).
class ByteStream {
 public:
  virtual ~ByteStream() = default;
  virtual bool Read(uint8_t* out, size_t n) = 0;
  virtual bool Skip(uint64_t n) = 0;
};

// A ByteStream over bytes in memory. REQUIRES: `data` outlives the stream.
class MemoryStream : public ByteStream {
 public:
  MemoryStream(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool Read(uint8_t* out, size_t n) override;
  bool Skip(uint64_t n) override;

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// 32-bit word at `p`, little-endian, byte-swapped when `swap` (a big-endian file).
uint32_t ReadWord(const uint8_t* p, bool swap);

// Checks the content of a matrix element that declares `size` bytes; `in` stands just
// after its 8-byte tag. On success `in` stands after the last sub-element checked,
// *used holding the bytes consumed (<= size). Messages start with `where` (the file
// and element: "x.mat: element 1").
Status CheckMatrixContent(const std::string& where, ByteStream* in, bool swap, uint64_t size, uint64_t* used);

}  // namespace depthcap::mat_internal
