// BVH motion capture (Biovision hierarchy), as in the CMU Graphics Lab database:
// reading the HIERARCHY and MOTION sections, and forward kinematics.
//
// Channels may come in any order per joint; rotations are applied in the order they
// are listed (for "Zrotation Xrotation Yrotation": v' = Rz * Rx * Ry * v), angles in
// degrees; a joint's translation is its OFFSET plus its position channels.
// Thread-safety: values and pure functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lib/core/status.h"
#include "lib/performer/vec3.h"

namespace depthcap {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;  // index into BvhClip::joints; -1 for the root
  Vec3 offset;      // from the parent, file units
  std::vector<BvhChannel> channels;
  size_t first_channel = 0;  // index of its first value in a frame
  bool has_end_site = false;
  Vec3 end_offset;  // the End Site's OFFSET, when has_end_site
};

struct BvhClip {
  std::string source;            // file name, for messages
  std::vector<BvhJoint> joints;  // parents before children (file order)
  size_t channel_count = 0;      // values per frame
  double frame_time_s = 0;
  size_t frame_count = 0;
  std::vector<double> values;  // frame_count * channel_count, frame-major
};

// Parses BVH text. Corruption naming `source` and the line for anything malformed:
// missing braces or keywords, an unknown channel, a non-number, a frame with the
// wrong number of values, fewer or more frames than declared.
Result<BvhClip> ParseBvh(std::string_view text, const std::string& source);

// Reads and parses a .bvh file (NotFound / IOError when it cannot be read).
Result<BvhClip> ReadBvhFile(const std::string& path);

struct BvhFramePositions {
  std::vector<Vec3> joints;     // per BvhClip::joints, file units and axes
  std::vector<Vec3> end_sites;  // per joint; equal to the joint when it has none
};

// Forward kinematics for frame `frame` (REQUIRES: frame < frame_count); the rest pose
// has every channel 0.
BvhFramePositions BvhPositions(const BvhClip& clip, size_t frame);
BvhFramePositions BvhRestPositions(const BvhClip& clip);

}  // namespace depthcap
