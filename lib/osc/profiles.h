// The three address spaces, as OscMessages (docs/osc.md is their reference).
// Internal to lib/osc: the Encoder chooses the profile, packs and encodes.
//
// A user's frame is a header (repeated in every datagram of that frame) and groups
// (each kept whole in one datagram): motion first, then joints in skeleton order.
//
// Thread-safety: pure functions.
#pragma once

#include <vector>

#include "lib/osc/messages.h"
#include "lib/osc/packet.h"

namespace depthcap::osc {

struct FrameParts {
  std::vector<OscMessage> header;
  std::vector<OscGroup> groups;
  PartSetter set_part = nullptr;  // fills "part k of n" header arguments, where the profile has them
};

// depthcap: /depthcap/user/<id>/frame, .../motion, .../joint/<name>, /depthcap/user/enter|leave,
// /depthcap/status.
FrameParts DepthcapFrame(const TargetFormat& f, const FrameMessage& m, const UserFrame& u);
std::vector<OscMessage> DepthcapEvent(int user_id, UserEvent e);
std::vector<OscMessage> DepthcapStatus(const StatusMessage& s);

// osceleton: /joint sifff (confidence >= 0.5 only), /new_user + /new_skel, /lost_user; the
// frame header /depthcap/frame and the heartbeat are depthcap's own addresses.
FrameParts OsceletonFrame(const TargetFormat& f, const FrameMessage& m, const UserFrame& u);
std::vector<OscMessage> OsceletonEvent(int user_id, UserEvent e);

// touchdesigner: one value per address, /p<id>/<joint>:tx|ty|tz, /p<id>/present, ...,
// /depthcap/status/<field>.
FrameParts TouchDesignerFrame(const TargetFormat& f, const FrameMessage& m, const UserFrame& u);
std::vector<OscMessage> TouchDesignerEvent(int user_id, UserEvent e);
std::vector<OscMessage> TouchDesignerStatus(const StatusMessage& s);

// OSCeleton's threshold: its joints below this confidence are not sent.
inline constexpr float kOsceletonMinConfidence = 0.5f;

}  // namespace depthcap::osc
