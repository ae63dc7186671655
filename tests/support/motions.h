// Generated motions for the store and daemon tests (no real data needed).
#pragma once

#include <string>

#include "lib/store/motion.h"

namespace depthcap::testing {

// A motion of `frames` frames whose values depend on `seed`, with its content hash set.
inline Motion MakeMotion(const std::string& name, int frames, int seed, int k = 16) {
  Motion m;
  m.uuid = NewUuid();
  m.name = name;
  m.action = "high arm wave";
  m.source = "test/" + name;
  m.fps = 15;
  m.created_at = "2026-01-01T00:00:00Z";
  for (int i = 0; i < frames; ++i) {
    MotionFrame f;
    f.frame_index = static_cast<uint32_t>(i);
    for (int j = 0; j < k; ++j)
      f.descriptor.values.push_back(static_cast<uint16_t>((seed * 7919 + i * 31 + j) % 65536));
    for (size_t j = 0; j < f.skeleton.joints.size(); ++j) {
      f.skeleton.joints[j].position = {0.5f * static_cast<float>(seed + i), 1.25f * static_cast<float>(j), 2000.1f};
      f.skeleton.joints[j].pixel = {160.3f, 120.7f};
      f.skeleton.joints[j].confidence = 0.5f;
    }
    f.stats.pixel_count = static_cast<uint32_t>(1000 + i);
    f.stats.min_u = 10;
    f.stats.max_u = 200;
    f.stats.min_v = 5;
    f.stats.max_v = 230;
    f.stats.centroid_px = {100.25f, 110.5f};
    f.stats.median_depth_mm = 2100;
    f.stats.centroid_mm = {-12.5f, 33.3f, 2101.7f};
    m.frames.push_back(f);
  }
  m.content_hash = ContentHash(m.frames);
  return m;
}

}  // namespace depthcap::testing
