// Mask: a binary image the size of a DepthFrame (1 = the person, 0 = not).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace depthcap {

struct Mask {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> data;  // row-major, each 0 or 1

  Mask() = default;
  Mask(int w, int h) : width(w), height(h), data(static_cast<size_t>(w) * static_cast<size_t>(h), 0) {}

  size_t index(int u, int v) const {
    return static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u);
  }
  uint8_t at(int u, int v) const { return data[index(u, v)]; }
  uint8_t& at(int u, int v) { return data[index(u, v)]; }
  size_t count() const;  // pixels set
};

// The first u in [u, end) with row[u] != 0, or end; eight bytes at a time over the
// empty stretches (most of a frame is not the person).
inline int NextSetInRow(const uint8_t* row, int u, int end) {
  while (u + 8 <= end) {
    uint64_t word;
    std::memcpy(&word, row + u, sizeof word);
    if (word == 0) {
      u += 8;
      continue;
    }
    if constexpr (std::endian::native == std::endian::little) return u + std::countr_zero(word) / 8;
    break;
  }
  while (u < end && row[u] == 0) ++u;
  return u;
}

// The first u in [u, end) with row[u] == 0, or end; eight bytes at a time over the
// stretches of ones (a wall or a body is long runs of candidates).
inline int NextClearInRow(const uint8_t* row, int u, int end) {
  constexpr uint64_t kOnes = 0x0101010101010101ull;
  while (u + 8 <= end) {
    uint64_t word;
    std::memcpy(&word, row + u, sizeof word);
    if (word != kOnes) break;  // a 0 (or a value other than 1: the bytes below decide)
    u += 8;
  }
  while (u < end && row[u] != 0) ++u;
  return u;
}

// Intersection over union of two masks of the same size; 1 when both are empty.
double MaskIoU(const Mask& a, const Mask& b);

}  // namespace depthcap
