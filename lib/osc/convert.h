// Values as a target wants them: units, mirroring, joint subsets, names, and numbers
// and strings fitted to OSC's 32-bit types. Internal to lib/osc.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/osc/messages.h"

namespace depthcap::osc {

struct Vec3f {
  float x = 0, y = 0, z = 0;
};

// A position in mm (camera frame) in `units`, X negated first when `mirror` (joint
// names are never swapped: r_hand is always the person's right hand).
Vec3f ConvertPosition(const Point3& mm, Units units, bool mirror);

// The joints a target sends, in the skeleton's order
// (head, neck, torso, l_shoulder, ...), each once; all 15 when `f.joints` is empty.
std::vector<Joint> SentJoints(const TargetFormat& f);

// TouchDesigner Kinect-CHOP style names: "head", "neck", "torso", "shoulder_l", ...
std::string_view TouchDesignerJointName(Joint j);

// `s` cut to at most kMaxStringBytes bytes, never inside a UTF-8 character.
std::string FitString(std::string_view s);
// `v` modulo 2^31: frame numbers and counters as non-negative int32.
int32_t Wrap31(uint64_t v);
// A µs time as whole seconds (floor) and the µs within that second (0..999999).
void SplitMicros(int64_t us, int32_t* seconds, int32_t* micros);

}  // namespace depthcap::osc
