#include "tests/osc/decode.h"

#include <catch2/catch.hpp>
#include <osc/OscReceivedElements.h>

namespace depthcap::osc::testing {

DecodedBundle Decode(const std::vector<uint8_t>& datagram) {
  DecodedBundle out;
  try {
    const ::osc::ReceivedPacket packet(reinterpret_cast<const char*>(datagram.data()), datagram.size());
    REQUIRE(packet.IsBundle());
    const ::osc::ReceivedBundle bundle(packet);
    out.timetag = bundle.TimeTag();
    for (auto e = bundle.ElementsBegin(); e != bundle.ElementsEnd(); ++e) {
      REQUIRE(e->IsMessage());
      const ::osc::ReceivedMessage m(*e);
      DecodedMessage d;
      d.address = m.AddressPattern();
      d.tags = m.TypeTags();
      for (auto a = m.ArgumentsBegin(); a != m.ArgumentsEnd(); ++a) {
        if (a->IsInt32()) {
          d.args.emplace_back(static_cast<int32_t>(a->AsInt32()));
        } else if (a->IsFloat()) {
          d.args.emplace_back(a->AsFloat());
        } else {
          REQUIRE(a->IsString());
          d.args.emplace_back(std::string(a->AsString()));
        }
      }
      out.messages.push_back(std::move(d));
    }
  } catch (const ::osc::Exception& e) {
    FAIL("oscpack could not parse the datagram: " << e.what());
  }
  return out;
}

}  // namespace depthcap::osc::testing
