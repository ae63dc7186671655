#include "lib/match/feature_database.h"

#include <cassert>

namespace depthcap {

void FeatureDatabase::AddMotion(const std::vector<uint16_t>& frames, size_t length) {
  assert(frames.size() == length * dim);
  motions.push_back({frame_count(), length});
  values.insert(values.end(), frames.begin(), frames.end());
  motion_of.insert(motion_of.end(), length, static_cast<uint32_t>(motions.size() - 1));
}

}  // namespace depthcap
