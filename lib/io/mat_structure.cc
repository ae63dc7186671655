#include "lib/io/mat_structure.h"

#include "lib/io/mat_inflate.h"
#include "lib/io/mat_matrix.h"

namespace depthcap {
namespace {

using mat_internal::CheckMatrixContent;
using mat_internal::InflateStream;
using mat_internal::MemoryStream;

constexpr size_t kHeaderBytes = 128;
constexpr size_t kTagBytes = 8;
constexpr uint32_t kMiMatrix = 14;
constexpr uint32_t kMiCompressed = 15;

uint32_t Read32(const std::vector<uint8_t>& b, size_t pos, bool swap) {
  return mat_internal::ReadWord(b.data() + pos, swap);
}

// A plain matrix element: its content, `size` bytes from `data`.
Status CheckPlainMatrix(const std::string& where, const uint8_t* data, uint32_t size, bool swap) {
  MemoryStream in(data, size);
  uint64_t used = 0;
  return CheckMatrixContent(where, &in, swap, size, &used);
}

// A compressed element: one zlib stream that inflates to exactly one matrix element.
Status CheckCompressedMatrix(const std::string& where, const uint8_t* data, uint32_t size, bool swap) {
  InflateStream in(data, size);
  uint8_t tag[kTagBytes];
  if (!in.Read(tag, sizeof tag)) return Status::Corruption(where + ": " + in.failure());
  const uint32_t type = mat_internal::ReadWord(tag, swap);
  const uint32_t inner = mat_internal::ReadWord(tag + 4, swap);
  if (type != kMiMatrix) {
    return Status::Corruption(where + ": inflates to data type " + std::to_string(type) + ", not a matrix");
  }
  uint64_t used = 0;
  const Status content = CheckMatrixContent(where, &in, swap, inner, &used);
  // A cut or corrupted stream shows first as content ending early: zlib says why.
  if (!content.ok() && !in.failure().empty()) return Status::Corruption(where + ": " + in.failure());
  DEPTHCAP_RETURN_IF_ERROR(content);
  if (!in.Skip(inner - used)) return Status::Corruption(where + ": " + in.failure());
  return in.Finish(where, "its matrix tag");
}

}  // namespace

Status CheckMatV5Structure(const std::string& name, const std::vector<uint8_t>& bytes) {
  if (bytes.size() < kHeaderBytes) {
    return Status::Corruption(name + ": " + std::to_string(bytes.size()) +
                              " bytes is too short for a MATLAB v5 file (header is 128 bytes)");
  }
  // Bytes 126-127 hold 'I' 'M' as written by a little-endian machine, 'M' 'I' by a
  // big-endian one.
  bool swap = false;
  if (bytes[126] == 'I' && bytes[127] == 'M') {
    swap = false;
  } else if (bytes[126] == 'M' && bytes[127] == 'I') {
    swap = true;
  } else {
    return Status::Corruption(name + ": not a MATLAB v5 file (no endian indicator in its header)");
  }
  size_t pos = kHeaderBytes;
  int elements = 0;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < kTagBytes) {
      return Status::Corruption(name + ": truncated: the file ends inside the tag of element " +
                                std::to_string(elements + 1) + " at byte " + std::to_string(pos));
    }
    const uint32_t type = Read32(bytes, pos, swap);
    const uint32_t size = Read32(bytes, pos + 4, swap);
    if (type != kMiMatrix && type != kMiCompressed) {
      return Status::Corruption(name + ": element " + std::to_string(elements + 1) + " at byte " + std::to_string(pos) +
                                " has data type " + std::to_string(type) + ", expected a matrix or compressed element");
    }
    const uint64_t end = uint64_t{pos} + kTagBytes + size;
    if (end > bytes.size()) {
      return Status::Corruption(name + ": truncated: element " + std::to_string(elements + 1) + " declares " +
                                std::to_string(size) + " bytes at byte " + std::to_string(pos) +
                                ", but the file ends after " + std::to_string(bytes.size()));
    }
    ++elements;
    const std::string where = name + ": element " + std::to_string(elements) + " at byte " + std::to_string(pos);
    const uint8_t* content = bytes.data() + pos + kTagBytes;
    DEPTHCAP_RETURN_IF_ERROR(type == kMiMatrix ? CheckPlainMatrix(where, content, size, swap)
                                               : CheckCompressedMatrix(where, content, size, swap));
    // Uncompressed elements are padded to 8 bytes; compressed ones are not.
    pos = static_cast<size_t>(type == kMiMatrix ? (end + 7) / 8 * 8 : end);
  }
  if (elements == 0) return Status::Corruption(name + ": MATLAB file holds no variable");
  return Status::Ok();
}

}  // namespace depthcap
