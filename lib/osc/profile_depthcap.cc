// The depthcap profile: our own address space, everything under /depthcap.
#include <string>

#include "lib/osc/convert.h"
#include "lib/osc/profiles.h"

namespace depthcap::osc {
namespace {

std::string UserPrefix(int user_id) { return "/depthcap/user/" + std::to_string(user_id); }

// Header arguments: frame, seconds, µs, part, parts; part and parts are the last two.
void SetPart(std::vector<OscMessage>* header, int32_t part, int32_t parts) {
  std::vector<OscArg>& args = header->front().args;
  args[args.size() - 2] = part;
  args[args.size() - 1] = parts;
}

}  // namespace

FrameParts DepthcapFrame(const TargetFormat& f, const FrameMessage& m, const UserFrame& u) {
  const std::string prefix = UserPrefix(u.user_id);
  FrameParts out;
  int32_t seconds = 0, micros = 0;
  SplitMicros(m.capture_time_us, &seconds, &micros);
  out.header.push_back({prefix + "/frame", {Wrap31(m.frame_number), seconds, micros, int32_t{0}, int32_t{1}}});
  out.set_part = SetPart;
  out.groups.push_back(
      {{prefix + "/motion",
        {int32_t{u.matched ? 1 : 0}, FitString(u.matched ? u.motion_name : ""), FitString(u.matched ? u.action : ""),
         u.matched ? u.progress : 0.0f, u.matched ? u.match_cost : 0.0f, u.matched ? u.match_confidence : 0.0f}}});
  for (Joint j : SentJoints(f)) {
    const JointState& s = u.skeleton[j];
    const Vec3f p = ConvertPosition(s.position, f.units, f.mirror);
    out.groups.push_back({{prefix + "/joint/" + std::string(JointName(j)), {p.x, p.y, p.z, s.confidence}}});
  }
  return out;
}

std::vector<OscMessage> DepthcapEvent(int user_id, UserEvent e) {
  return {{e == UserEvent::kEnter ? "/depthcap/user/enter" : "/depthcap/user/leave", {int32_t{user_id}}}};
}

std::vector<OscMessage> DepthcapStatus(const StatusMessage& s) {
  return {{"/depthcap/status",
           {static_cast<float>(s.fps), FitString(s.camera_state), FitString(s.database_identity), Wrap31(s.frames),
            Wrap31(s.dropped_frames), static_cast<float>(s.uptime_s), Wrap31(s.send_errors), Wrap31(s.users),
            Wrap31(s.dropped_detections)}}};
}

}  // namespace depthcap::osc
