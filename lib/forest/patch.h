// DepthPatch: the person's pixels of one depth frame, cropped to their bounding box,
// as the forest's features read them. Every pixel outside the person (not in the
// mask, no reading, outside the box or the image) reads as 0, so a patch answers
// exactly as the whole masked frame would, at a fraction of the memory.
//
// Thread-safety: a value; const methods may run on several threads at once.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"

namespace depthcap::forest {

class DepthPatch {
 public:
  DepthPatch() = default;
  // The pixels of `frame` where `mask` is 1 and the depth is > 0, in the mask's
  // bounding box. REQUIRES: the mask has the frame's size. An empty patch when there
  // is no such pixel.
  DepthPatch(const DepthFrame& frame, const Mask& mask);

  bool empty() const { return w_ == 0; }
  int x0() const { return x0_; }  // the box's first column and row in the frame
  int y0() const { return y0_; }
  int width() const { return w_; }
  int height() const { return h_; }
  size_t bytes() const { return depth_.size() * sizeof(uint16_t); }
  long person_pixels() const { return person_; }  // pixels with a depth

  // The person's depth at frame pixel (u, v), mm; 0 off the person. Any int64
  // coordinates are allowed (a probe can land far outside the image).
  int32_t Read(int64_t u, int64_t v) const {
    // Unsigned: a negative difference wraps above the box, one compare per axis.
    const uint64_t x = static_cast<uint64_t>(u - x0_), y = static_cast<uint64_t>(v - y0_);
    if (x >= static_cast<uint64_t>(w_) || y >= static_cast<uint64_t>(h_)) return 0;
    return depth_[static_cast<size_t>(y) * static_cast<size_t>(w_) + static_cast<size_t>(x)];
  }
  // The raw sample at patch pixel (x, y): 0 off the person. REQUIRES: inside the box.
  uint16_t At(int x, int y) const {
    return depth_[static_cast<size_t>(y) * static_cast<size_t>(w_) + static_cast<size_t>(x)];
  }

 private:
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  long person_ = 0;
  std::vector<uint16_t> depth_;  // row-major w_ * h_, 0 = not the person
};

}  // namespace depthcap::forest
