#include "lib/core/mask.h"

#include <cassert>

namespace depthcap {

size_t Mask::count() const {
  size_t n = 0;
  for (uint8_t b : data) n += b != 0;
  return n;
}

double MaskIoU(const Mask& a, const Mask& b) {
  assert(a.width == b.width && a.height == b.height);
  size_t inter = 0;
  size_t uni = 0;
  for (size_t i = 0; i < a.data.size(); ++i) {
    const bool x = a.data[i] != 0;
    const bool y = b.data[i] != 0;
    inter += x && y;
    uni += x || y;
  }
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

}  // namespace depthcap
