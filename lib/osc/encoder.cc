#include <algorithm>

#include "lib/osc/messages.h"
#include "lib/osc/packet.h"
#include "lib/osc/profiles.h"

namespace depthcap::osc {

Encoder::Encoder(TargetFormat f) : format_(std::move(f)) {
  format_.max_datagram_bytes = std::max(format_.max_datagram_bytes, kMinMaxDatagramBytes);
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
    for (Datagram& d : PackBundles(parts.header, parts.groups, format_.max_datagram_bytes, parts.set_part)) {
      out.push_back(std::move(d));
    }
  }
  return out;
}

std::vector<Datagram> Encoder::EncodeEvent(int user_id, UserEvent e) {
  const bool changed = e == UserEvent::kEnter ? announced_.insert(user_id).second : announced_.erase(user_id) > 0;
  if (!changed) return {};
  switch (format_.profile) {
    case Profile::kDepthcap: return {EncodeBundle(DepthcapEvent(user_id, e))};
    case Profile::kOsceleton: return {EncodeBundle(OsceletonEvent(user_id, e))};
    case Profile::kTouchDesigner: return {EncodeBundle(TouchDesignerEvent(user_id, e))};
  }
  return {};
}

std::vector<Datagram> Encoder::EncodeStatus(const StatusMessage& s) {
  if (!format_.heartbeat) return {};
  // The osceleton profile has no heartbeat of its own: it sends depthcap's.
  if (format_.profile == Profile::kTouchDesigner) return {EncodeBundle(TouchDesignerStatus(s))};
  return {EncodeBundle(DepthcapStatus(s))};
}

}  // namespace depthcap::osc
