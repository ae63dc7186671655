#include "lib/performer/motion.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "lib/performer/vec3.h"

namespace depthcap {
namespace {

double WrapTime(double t, double duration) {
  if (!(duration > 0)) return 0;
  const double w = std::fmod(t, duration);
  return w < 0 ? w + duration : w;
}

Pose SampleKeyframes(const Motion& m, double t) {
  const std::vector<Keyframe>& k = m.keyframes;
  size_t i = 0;
  while (i + 1 < k.size() && k[i + 1].time_s <= t) ++i;
  const Keyframe& a = k[i];
  const Keyframe& b = k[(i + 1) % k.size()];
  const double end = i + 1 < k.size() ? b.time_s : m.duration_s + k.front().time_s;
  const double span = end - a.time_s;
  double phase = span > 0 ? (t - a.time_s) / span : 0;
  if (phase < 0) phase += m.duration_s / span;  // t before the first keyframe
  const double eased = 0.5 - 0.5 * std::cos(3.14159265358979323846 * std::fmin(std::fmax(phase, 0.0), 1.0));
  return PoseFromAngles(m.body, BlendAngles(a.angles, b.angles, static_cast<float>(eased)));
}

Pose SampleFrames(const Motion& m, double t) {
  const size_t n = m.frames.size();
  const double f = m.frame_time_s > 0 ? t / m.frame_time_s : 0;
  const size_t i = std::min(static_cast<size_t>(f), n - 1);
  const size_t j = (i + 1) % n;
  const double w = std::fmin(std::fmax(f - static_cast<double>(i), 0.0), 1.0);
  const double scale = m.native_height_mm > 0 ? m.body.height_mm / m.native_height_mm : 1.0;
  Pose p;
  for (size_t q = 0; q < kJointCount; ++q) {
    const Vec3 a = ToVec3(m.frames[i].joints[q]), b = ToVec3(m.frames[j].joints[q]);
    p.joints[q] = ToPoint3((a + (b - a) * w) * scale);
  }
  return p;
}

}  // namespace

Pose SampleMotion(const Motion& m, double t_seconds) {
  assert(!m.keyframes.empty() || !m.frames.empty());
  const double t = WrapTime(t_seconds, m.duration_s);
  if (!m.keyframes.empty()) return SampleKeyframes(m, t);
  return SampleFrames(m, t);
}

}  // namespace depthcap
