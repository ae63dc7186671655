#include "lib/osc/convert.h"

#include <array>

namespace depthcap::osc {
namespace {

constexpr std::array<std::string_view, kJointCount> kTouchDesignerNames = {
    "head",   "neck",  "torso",  "shoulder_l", "elbow_l", "hand_l", "shoulder_r", "elbow_r",
    "hand_r", "hip_l", "knee_l", "foot_l",     "hip_r",   "knee_r", "foot_r"};

// OSCeleton's normalisation (docs/osc.md, "osceleton"): mm to its 0..1 x, y and 0..7 z.
// OSCeleton turns OpenNI's mirroring off and computes (1280 - X) / 2560 from the
// camera's own view; our camera frame is the mirror view (X = -X of that), hence + X.
constexpr float kOsceletonHalfWidthMm = 1280, kOsceletonWidthMm = 2560;
constexpr float kOsceletonHalfHeightMm = 960, kOsceletonHeightMm = 1920;
constexpr float kOsceletonDepthScale = 7.8125f / 10000;

}  // namespace

Vec3f ConvertPosition(const Point3& mm, Units units, bool mirror) {
  const float x = mirror ? -mm.x : mm.x;
  switch (units) {
    case Units::kMillimetres: return {x, mm.y, mm.z};
    case Units::kMetres: return {x / 1000, mm.y / 1000, mm.z / 1000};
    case Units::kOsceletonNormalised:
      return {(kOsceletonHalfWidthMm + x) / kOsceletonWidthMm, (kOsceletonHalfHeightMm - mm.y) / kOsceletonHeightMm,
              mm.z * kOsceletonDepthScale};
  }
  return {x, mm.y, mm.z};
}

std::vector<Joint> SentJoints(const TargetFormat& f) {
  std::vector<Joint> out;
  for (size_t i = 0; i < kJointCount; ++i) {
    const Joint j = static_cast<Joint>(i);
    bool wanted = f.joints.empty();
    for (Joint w : f.joints) wanted = wanted || w == j;
    if (wanted) out.push_back(j);
  }
  return out;
}

std::string_view TouchDesignerJointName(Joint j) { return kTouchDesignerNames[static_cast<size_t>(j)]; }

std::string FitString(std::string_view s) {
  if (s.size() <= kMaxStringBytes) return std::string(s);
  size_t n = kMaxStringBytes;
  // Back off continuation bytes (10xxxxxx) so the cut falls before a character's lead byte.
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return std::string(s.substr(0, n));
}

int32_t Wrap31(uint64_t v) { return static_cast<int32_t>(v & 0x7FFFFFFFu); }

void SplitMicros(int64_t us, int32_t* seconds, int32_t* micros) {
  int64_t s = us / 1000000;
  int64_t r = us % 1000000;
  if (r < 0) {
    r += 1000000;
    s -= 1;
  }
  *seconds = static_cast<int32_t>(s);
  *micros = static_cast<int32_t>(r);
}

}  // namespace depthcap::osc
