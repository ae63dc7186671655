#include "lib/forest/patch.h"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace depthcap::forest {

namespace {

// The first and last set byte of row `v` of the mask (-1, -1 when none), skipping
// zero bytes eight at a time.
void RowExtent(const Mask& mask, int v, int* first, int* last) {
  const uint8_t* row = mask.data.data() + mask.index(0, v);
  const int w = mask.width;
  int a = 0;
  while (a + 8 <= w) {
    uint64_t word;
    std::memcpy(&word, row + a, 8);
    if (word != 0) break;
    a += 8;
  }
  while (a < w && row[a] == 0) ++a;
  if (a == w) {
    *first = *last = -1;
    return;
  }
  int b = w - 1;
  while (b >= a + 8) {
    uint64_t word;
    std::memcpy(&word, row + b - 7, 8);
    if (word != 0) break;
    b -= 8;
  }
  while (row[b] == 0) --b;
  *first = a, *last = b;
}

}  // namespace

DepthPatch::DepthPatch(const DepthFrame& frame, const Mask& mask) {
  assert(mask.width == frame.width && mask.height == frame.height);
  int min_u = frame.width, min_v = frame.height, max_u = -1, max_v = -1;
  for (int v = 0; v < frame.height; ++v) {
    int a, b;
    RowExtent(mask, v, &a, &b);
    if (a < 0) continue;
    min_u = std::min(min_u, a), max_u = std::max(max_u, b);
    min_v = std::min(min_v, v), max_v = v;
  }
  if (max_u < 0) return;
  x0_ = min_u, y0_ = min_v, w_ = max_u - min_u + 1, h_ = max_v - min_v + 1;
  depth_.assign(static_cast<size_t>(w_) * static_cast<size_t>(h_), 0);
  uint16_t* out = depth_.data();
  for (int y = 0; y < h_; ++y) {
    const uint8_t* m = mask.data.data() + mask.index(x0_, y + y0_);
    const uint16_t* d = frame.depth_mm.data() + frame.index(x0_, y + y0_);
    for (int x = 0; x < w_; ++x) *out++ = m[x] != 0 ? d[x] : 0;
  }
  person_ = 0;
  for (uint16_t d : depth_) person_ += d != 0;
  if (person_ == 0) *this = DepthPatch();
}

}  // namespace depthcap::forest
