#include "lib/fixed/fixed.h"

namespace depthcap::fixed {

// Digit-by-digit (restoring) square root, two bits of n per step: no floating point,
// no division, exact floor for every input.
uint64_t IntegerSqrt(uint64_t n) {
  uint64_t root = 0;
  uint64_t bit = uint64_t{1} << 62;  // the highest power of four
  while (bit > n) bit >>= 2;
  while (bit != 0) {
    if (n >= root + bit) {
      n -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

}  // namespace depthcap::fixed
