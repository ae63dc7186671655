// FeatureDatabase: every database frame's feature vector (uint16, one length for
// all) in one array, and which motion each frame belongs to. What the index and the
// matcher read; built by FeaturesOf() (features.h) from a loaded MotionDatabase, or
// by the caller from features of its own (depthcap eval).
//
// Thread-safety: a plain value; immutable once built.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/match/dtw.h"
#include "lib/store/motion.h"

namespace depthcap {

struct FeatureDatabase {
  struct Span {
    size_t first = 0;   // index of the motion's first frame in `values` rows
    size_t length = 0;  // frames
  };
  size_t dim = 0;
  std::vector<uint16_t> values;     // frame_count() x dim, row-major
  std::vector<Span> motions;        // in database order
  std::vector<uint32_t> motion_of;  // per frame: its motion

  size_t frame_count() const { return motion_of.size(); }
  const uint16_t* frame(size_t f) const { return values.data() + f * dim; }
  SequenceView motion(size_t k) const { return {frame(motions[k].first), motions[k].length, dim}; }
  // Appends one motion of `length` frames (length x dim values).
  // REQUIRES: frames.size() == length * dim.
  void AddMotion(const std::vector<uint16_t>& frames, size_t length);
};

}  // namespace depthcap
