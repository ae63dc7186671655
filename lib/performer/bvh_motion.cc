#include "lib/performer/bvh_motion.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>

namespace depthcap {
namespace {

std::string Normalise(std::string_view name) {
  const size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Candidate names (normalised, without the side) for each joint that has a side.
struct SidedNames {
  Joint left, right;
  std::vector<std::string> names;
};

const std::vector<SidedNames>& SidedCandidates() {
  static const std::vector<SidedNames> table{
      {Joint::kLeftShoulder, Joint::kRightShoulder, {"arm", "upperarm", "shoulder"}},
      {Joint::kLeftElbow, Joint::kRightElbow, {"forearm", "lowerarm", "elbow"}},
      {Joint::kLeftHand, Joint::kRightHand, {"hand", "wrist"}},
      {Joint::kLeftHip, Joint::kRightHip, {"upleg", "upperleg", "thigh", "hip"}},
      {Joint::kLeftKnee, Joint::kRightKnee, {"leg", "lowerleg", "shin", "knee"}},
      {Joint::kLeftFoot, Joint::kRightFoot, {"foot", "ankle"}},
  };
  return table;
}

int FindJoint(const std::vector<std::string>& normalised, const std::vector<std::string>& wanted) {
  for (const std::string& w : wanted)
    for (size_t i = 0; i < normalised.size(); ++i)
      if (normalised[i] == w) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> WithSide(const std::vector<std::string>& names, const std::string& side_long,
                                  const std::string& side_short) {
  std::vector<std::string> out;
  for (const std::string& n : names) out.push_back(side_long + n);
  for (const std::string& n : names) out.push_back(side_short + n);
  return out;
}

constexpr int kTorsoFromSpine = -2;  // mapping marker: computed, not a BVH joint

Status MapJoints(const BvhClip& clip, std::array<int, kJointCount>* map) {
  std::vector<std::string> names;
  for (const BvhJoint& j : clip.joints) names.push_back(Normalise(j.name));
  auto set = [&](Joint j, const std::vector<std::string>& wanted) {
    (*map)[static_cast<size_t>(j)] = FindJoint(names, wanted);
  };
  set(Joint::kHead, {"head"});
  set(Joint::kNeck, {"neck", "neck1", "lowerneck"});
  for (const SidedNames& s : SidedCandidates()) {
    set(s.left, WithSide(s.names, "left", "l"));
    set(s.right, WithSide(s.names, "right", "r"));
  }
  set(Joint::kTorso, {"torso"});
  if ((*map)[static_cast<size_t>(Joint::kTorso)] < 0) (*map)[static_cast<size_t>(Joint::kTorso)] = kTorsoFromSpine;
  for (size_t j = 0; j < kJointCount; ++j) {
    if ((*map)[j] == -1)
      return Status::NotSupported(clip.source + ": no BVH joint maps onto " +
                                  std::string(JointName(static_cast<Joint>(j))));
  }
  return Status::Ok();
}

// Our 15 joints in file units and axes for one frame's positions.
std::array<Vec3, kJointCount> Pick(const BvhClip& clip, const BvhFramePositions& p,
                                   const std::array<int, kJointCount>& map) {
  std::array<Vec3, kJointCount> out;
  for (size_t j = 0; j < kJointCount; ++j) {
    const int i = map[j];
    if (i < 0) continue;
    const size_t k = static_cast<size_t>(i);
    out[j] = p.joints[k];
    if (static_cast<Joint>(j) == Joint::kHead && clip.joints[k].has_end_site)
      out[j] = (p.joints[k] + p.end_sites[k]) * 0.5;
  }
  const Vec3 hips = (out[static_cast<size_t>(Joint::kLeftHip)] + out[static_cast<size_t>(Joint::kRightHip)]) * 0.5;
  if (map[static_cast<size_t>(Joint::kTorso)] == kTorsoFromSpine)
    out[static_cast<size_t>(Joint::kTorso)] = hips + (out[static_cast<size_t>(Joint::kNeck)] - hips) * 0.52;
  return out;
}

double LowestY(const BvhFramePositions& p) {
  double y = std::numeric_limits<double>::infinity();
  for (const Vec3& v : p.joints) y = std::min(y, v.y);
  for (const Vec3& v : p.end_sites) y = std::min(y, v.y);
  return y;
}

}  // namespace

double BvhRestHeight(const BvhClip& clip) {
  const BvhFramePositions rest = BvhRestPositions(clip);
  double top = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : rest.joints) top = std::max(top, v.y);
  for (const Vec3& v : rest.end_sites) top = std::max(top, v.y);
  return rest.joints.empty() ? 0 : top - LowestY(rest);
}

double DetectBvhUnitMm(const BvhClip& clip) {
  const double h = BvhRestHeight(clip);
  double best = 1, best_error = std::numeric_limits<double>::infinity();
  for (double unit : {1.0, 10.0, 25.4, 25.4 / 0.45, 1000.0}) {
    const double error = h > 0 ? std::fabs(std::log(h * unit / 1700.0)) : 0;
    if (error < best_error) best = unit, best_error = error;
  }
  return best;
}

Result<MotionClip> MotionFromBvh(const BvhClip& clip, const BvhImportOptions& options) {
  if (clip.joints.empty() || clip.frame_count == 0)
    return Status::InvalidArgument(clip.source + ": no joints or frames");
  std::array<int, kJointCount> map{};
  DEPTHCAP_RETURN_IF_ERROR(MapJoints(clip, &map));
  const double unit = DetectBvhUnitMm(clip);
  std::vector<std::array<Vec3, kJointCount>> raw;
  double floor_y = std::numeric_limits<double>::infinity();
  Vec3 across{};  // sum of left-to-right hip vectors, BVH axes
  for (size_t f = 0; f < clip.frame_count; ++f) {
    const BvhFramePositions p = BvhPositions(clip, f);
    floor_y = std::min(floor_y, LowestY(p));
    raw.push_back(Pick(clip, p, map));
    across =
        across + (raw.back()[static_cast<size_t>(Joint::kRightHip)] - raw.back()[static_cast<size_t>(Joint::kLeftHip)]);
  }
  // Body frame: x = -BVH x (BVH puts the left side at +X, facing +Z), then a turn
  // about y that brings the hips' average left-to-right direction onto +x.
  const double vx = -across.x, vz = across.z, n = std::hypot(vx, vz);
  const double c = n > 0 ? vx / n : 1, s = n > 0 ? vz / n : 0;
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_z = lo_x, hi_z = -lo_x;
  for (auto& frame : raw) {
    for (Vec3& v : frame) {
      const double x = -v.x, z = v.z;
      v = Vec3{x * c + z * s, v.y - floor_y, -x * s + z * c} * unit;
    }
    const Vec3 hips =
        (frame[static_cast<size_t>(Joint::kLeftHip)] + frame[static_cast<size_t>(Joint::kRightHip)]) * 0.5;
    lo_x = std::min(lo_x, hips.x), hi_x = std::max(hi_x, hips.x), lo_z = std::min(lo_z, hips.z),
    hi_z = std::max(hi_z, hips.z);
  }
  MotionClip m;
  m.name = clip.source.substr(clip.source.find_last_of('/') + 1);
  m.frame_time_s = clip.frame_time_s;
  m.duration_s = clip.frame_time_s * static_cast<double>(clip.frame_count);
  m.native_height_mm = BvhRestHeight(clip) * unit;
  m.body.height_mm = options.height_mm > 0 ? options.height_mm : m.native_height_mm;
  for (const auto& frame : raw) {
    const Vec3 hips =
        (frame[static_cast<size_t>(Joint::kLeftHip)] + frame[static_cast<size_t>(Joint::kRightHip)]) * 0.5;
    const Vec3 centre = options.keep_travel ? Vec3{(lo_x + hi_x) / 2, 0, (lo_z + hi_z) / 2} : Vec3{hips.x, 0, hips.z};
    Pose p;
    for (size_t j = 0; j < kJointCount; ++j) p.joints[j] = ToPoint3(frame[j] - centre);
    m.frames.push_back(p);
  }
  return m;
}

}  // namespace depthcap
