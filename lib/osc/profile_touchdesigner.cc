// The touchdesigner profile: one value per address, so that every address becomes one
// channel of an OSC In CHOP, named like the Kinect CHOP's ("p1/hand_l:tx").
#include <string>

#include "lib/osc/convert.h"
#include "lib/osc/profiles.h"

namespace depthcap::osc {
namespace {

std::string UserPrefix(int user_id) { return "/p" + std::to_string(user_id); }

OscMessage One(std::string address, OscArg value) { return {std::move(address), {std::move(value)}}; }

}  // namespace

FrameParts TouchDesignerFrame(const TargetFormat& f, const FrameMessage& m, const UserFrame& u) {
  const std::string p = UserPrefix(u.user_id);
  FrameParts out;
  out.header.push_back(One(p + "/frame", Wrap31(m.frame_number)));
  out.header.push_back(One(p + "/time", static_cast<float>(static_cast<double>(m.capture_time_us) / 1e6)));
  out.groups.push_back({One(p + "/present", 1.0f), One(p + "/matched", u.matched ? 1.0f : 0.0f),
                        One(p + "/progress", u.matched ? u.progress : 0.0f),
                        One(p + "/confidence", u.matched ? u.match_confidence : 0.0f),
                        One(p + "/cost", u.matched ? u.match_cost : 0.0f)});
  // Strings (for an OSC In DAT; a CHOP has no string channels), one group each.
  out.groups.push_back({One(p + "/motion", FitString(u.matched ? u.motion_name : ""))});
  out.groups.push_back({One(p + "/action", FitString(u.matched ? u.action : ""))});
  for (Joint j : SentJoints(f)) {
    const JointState& s = u.skeleton[j];
    const Vec3f v = ConvertPosition(s.position, f.units, f.mirror);
    const std::string joint = p + "/" + std::string(TouchDesignerJointName(j));
    out.groups.push_back({One(joint + ":tx", v.x), One(joint + ":ty", v.y), One(joint + ":tz", v.z)});
  }
  return out;
}

std::vector<OscMessage> TouchDesignerEvent(int user_id, UserEvent e) {
  return {One(UserPrefix(user_id) + "/present", e == UserEvent::kEnter ? 1.0f : 0.0f)};
}

std::vector<OscMessage> TouchDesignerStatus(const StatusMessage& s) {
  return {One("/depthcap/status/fps", static_cast<float>(s.fps)),
          One("/depthcap/status/streaming", s.camera_state == "streaming" ? 1.0f : 0.0f),
          One("/depthcap/status/frames", Wrap31(s.frames)),
          One("/depthcap/status/dropped_frames", Wrap31(s.dropped_frames)),
          One("/depthcap/status/uptime", static_cast<float>(s.uptime_s)),
          One("/depthcap/status/camera", FitString(s.camera_state)),
          One("/depthcap/status/database", FitString(s.database_identity)),
          One("/depthcap/status/send_errors", Wrap31(s.send_errors)),
          One("/depthcap/status/users", Wrap31(s.users)),
          One("/depthcap/status/dropped_detections", Wrap31(s.dropped_detections))};
}

}  // namespace depthcap::osc
