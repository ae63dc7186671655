// The osceleton profile: what patches written for OSCeleton (Sensebloom/OSCeleton,
// README.md "OSC Message format") already understand.
#include <string>

#include "lib/osc/convert.h"
#include "lib/osc/profiles.h"

namespace depthcap::osc {
namespace {

// Header arguments: user, frame, seconds, µs, part, parts.
void SetPart(std::vector<OscMessage>* header, int32_t part, int32_t parts) {
  std::vector<OscArg>& args = header->front().args;
  args[args.size() - 2] = part;
  args[args.size() - 1] = parts;
}

}  // namespace

FrameParts OsceletonFrame(const TargetFormat& f, const FrameMessage& m, const UserFrame& u) {
  FrameParts out;
  int32_t seconds = 0, micros = 0;
  SplitMicros(m.capture_time_us, &seconds, &micros);
  out.header.push_back(
      {"/depthcap/frame", {int32_t{u.user_id}, Wrap31(m.frame_number), seconds, micros, int32_t{0}, int32_t{1}}});
  out.set_part = SetPart;
  for (Joint j : SentJoints(f)) {
    const JointState& s = u.skeleton[j];
    if (s.confidence < kOsceletonMinConfidence) continue;
    const Vec3f p = ConvertPosition(s.position, f.units, f.mirror);
    out.groups.push_back({{"/joint", {std::string(JointName(j)), int32_t{u.user_id}, p.x, p.y, p.z}}});
  }
  return out;
}

std::vector<OscMessage> OsceletonEvent(int user_id, UserEvent e) {
  if (e == UserEvent::kEnter) {
    // Our skeleton needs no calibration pose: the skeleton is there as the user is.
    return {{"/new_user", {int32_t{user_id}}}, {"/new_skel", {int32_t{user_id}}}};
  }
  return {{"/lost_user", {int32_t{user_id}}}};
}

}  // namespace depthcap::osc
