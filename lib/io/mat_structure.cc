#include "lib/io/mat_structure.h"

namespace depthcap {
namespace {

constexpr size_t kHeaderBytes = 128;
constexpr size_t kTagBytes = 8;
constexpr uint32_t kMiMatrix = 14;
constexpr uint32_t kMiCompressed = 15;

uint32_t Read32(const std::vector<uint8_t>& b, size_t pos, bool swap) {
  const uint32_t le = static_cast<uint32_t>(b[pos]) | static_cast<uint32_t>(b[pos + 1]) << 8 |
                      static_cast<uint32_t>(b[pos + 2]) << 16 | static_cast<uint32_t>(b[pos + 3]) << 24;
  if (!swap) return le;
  return (le >> 24) | ((le >> 8) & 0xff00u) | ((le << 8) & 0xff0000u) | (le << 24);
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
    const uint64_t size = Read32(bytes, pos + 4, swap);
    if (type != kMiMatrix && type != kMiCompressed) {
      return Status::Corruption(name + ": element " + std::to_string(elements + 1) + " at byte " +
                                std::to_string(pos) + " has data type " + std::to_string(type) +
                                ", expected a matrix or compressed element");
    }
    const uint64_t end = pos + kTagBytes + size;
    if (end > bytes.size()) {
      return Status::Corruption(name + ": truncated: element " + std::to_string(elements + 1) +
                                " declares " + std::to_string(size) + " bytes at byte " +
                                std::to_string(pos) + ", but the file ends after " +
                                std::to_string(bytes.size()));
    }
    // Uncompressed elements are padded to 8 bytes; compressed ones are not.
    pos = static_cast<size_t>(type == kMiMatrix ? (end + 7) / 8 * 8 : end);
    ++elements;
  }
  if (elements == 0) return Status::Corruption(name + ": MATLAB file holds no variable");
  return Status::Ok();
}

}  // namespace depthcap
