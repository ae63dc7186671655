#include <algorithm>

#include "lib/osc/messages.h"
#include "lib/osc/packet.h"
#include "lib/osc/profiles.h"

namespace depthcap::osc {
namespace {

// One bundle of `messages`, or (plain) one datagram per message.
std::vector<Datagram> Pack(const std::vector<OscMessage>& messages, bool plain) {
  if (!plain) return {EncodeBundle(messages)};
  std::vector<Datagram> out;
  for (const OscMessage& m : messages) out.push_back(EncodeMessage(m));
  return out;
}

// A frame without bundles: the header once (part 0 of 1), then every group's
// messages, one datagram each.
std::vector<Datagram> PackPlain(FrameParts parts) {
  if (parts.set_part) parts.set_part(&parts.header, 0, 1);
  std::vector<OscMessage> messages = parts.header;
  for (const OscGroup& g : parts.groups) messages.insert(messages.end(), g.begin(), g.end());
  return Pack(messages, true);
}

}  // namespace

Units DefaultUnits(Profile p) { return p == Profile::kOsceleton ? Units::kOsceletonNormalised : Units::kMetres; }

Encoder::Encoder(TargetFormat f) : format_(std::move(f)) {
  format_.max_datagram_bytes = std::clamp(format_.max_datagram_bytes, kMinMaxDatagramBytes, kMaxMaxDatagramBytes);
}

std::vector<Datagram> Encoder::EncodeFrame(const FrameMessage& m) {
  std::vector<Datagram> out;
  for (const UserFrame& u : m.users) {
    for (Datagram& d : EncodeEvent(u.user_id, UserEvent::kEnter)) out.push_back(std::move(d));
    FrameParts parts;
    switch (format_.profile) {
      case Profile::kDepthcap: parts = DepthcapFrame(format_, m, u); break;
      case Profile::kOsceleton: parts = OsceletonFrame(format_, m, u); break;
      case Profile::kTouchDesigner: parts = TouchDesignerFrame(format_, m, u); break;
    }
    std::vector<Datagram> frame =
        format_.bundles ? PackBundles(parts.header, parts.groups, format_.max_datagram_bytes, parts.set_part)
                        : PackPlain(std::move(parts));
    for (Datagram& d : frame) out.push_back(std::move(d));
  }
  return out;
}

std::vector<Datagram> Encoder::EncodeEvent(int user_id, UserEvent e) {
  const bool changed = e == UserEvent::kEnter ? announced_.insert(user_id).second : announced_.erase(user_id) > 0;
  if (!changed) return {};
  switch (format_.profile) {
    case Profile::kDepthcap: return Pack(DepthcapEvent(user_id, e), !format_.bundles);
    // OSCeleton sent its user events as plain messages, never in bundles.
    case Profile::kOsceleton: return Pack(OsceletonEvent(user_id, e), true);
    case Profile::kTouchDesigner: return Pack(TouchDesignerEvent(user_id, e), !format_.bundles);
  }
  return {};
}

std::vector<Datagram> Encoder::EncodeLeaveAll() {
  std::vector<Datagram> out;
  const std::set<int> users = announced_;
  for (int id : users) {
    for (Datagram& d : EncodeEvent(id, UserEvent::kLeave)) out.push_back(std::move(d));
  }
  return out;
}

std::vector<Datagram> Encoder::EncodeStatus(const StatusMessage& s) {
  if (!format_.heartbeat) return {};
  // The osceleton profile has no heartbeat of its own: it sends depthcap's.
  const std::vector<OscMessage> messages =
      format_.profile == Profile::kTouchDesigner ? TouchDesignerStatus(s) : DepthcapStatus(s);
  if (!format_.bundles) return Pack(messages, true);
  // One bundle, split between messages if long strings make it too large.
  std::vector<OscGroup> groups;
  for (const OscMessage& m : messages) groups.push_back({m});
  return PackBundles({}, groups, format_.max_datagram_bytes);
}

}  // namespace depthcap::osc
