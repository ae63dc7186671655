// The bounding box of a mask's set pixels, found by looking at every pixel: the
// oracle for the boxes segmentation keeps while it marks its candidates.
#pragma once

#include <algorithm>

#include "lib/core/mask.h"
#include "lib/segment/components.h"

namespace depthcap::testing {

// Only the box is set; empty (min > max) when no pixel is set.
inline Region SetPixelsBox(const Mask& mask) {
  Region box;
  box.min_u = mask.width, box.min_v = mask.height, box.max_u = -1, box.max_v = -1;
  for (int v = 0; v < mask.height; ++v)
    for (int u = 0; u < mask.width; ++u) {
      if (!mask.at(u, v)) continue;
      box.min_u = std::min(box.min_u, u), box.max_u = std::max(box.max_u, u);
      box.min_v = std::min(box.min_v, v), box.max_v = std::max(box.max_v, v);
    }
  return box;
}

}  // namespace depthcap::testing
