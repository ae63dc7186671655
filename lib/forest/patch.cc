#include "lib/forest/patch.h"

#include <algorithm>
#include <cassert>

namespace depthcap::forest {

DepthPatch::DepthPatch(const DepthFrame& frame, const Mask& mask) {
  assert(mask.width == frame.width && mask.height == frame.height);
  int min_u = frame.width, min_v = frame.height, max_u = -1, max_v = -1;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (mask.at(u, v) == 0 || frame.at(u, v) == 0) continue;
      min_u = std::min(min_u, u), max_u = std::max(max_u, u);
      min_v = std::min(min_v, v), max_v = std::max(max_v, v);
    }
  }
  if (max_u < 0) return;
  x0_ = min_u, y0_ = min_v, w_ = max_u - min_u + 1, h_ = max_v - min_v + 1;
  depth_.assign(static_cast<size_t>(w_) * static_cast<size_t>(h_), 0);
  for (int y = 0; y < h_; ++y) {
    for (int x = 0; x < w_; ++x) {
      const int u = x + x0_, v = y + y0_;
      if (mask.at(u, v) != 0)
        depth_[static_cast<size_t>(y) * static_cast<size_t>(w_) + static_cast<size_t>(x)] = frame.at(u, v);
    }
  }
}

}  // namespace depthcap::forest
