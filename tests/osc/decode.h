// Test helper: datagrams decoded with oscpack's own parser (ReceivedPacket), into
// plain values the tests compare.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace depthcap::osc::testing {

using Value = std::variant<int32_t, float, std::string>;

struct DecodedMessage {
  std::string address;
  std::string tags;  // type tags without the leading ','
  std::vector<Value> args;

  int32_t Int(size_t i) const { return std::get<int32_t>(args.at(i)); }
  float Float(size_t i) const { return std::get<float>(args.at(i)); }
  const std::string& String(size_t i) const { return std::get<std::string>(args.at(i)); }
};

struct DecodedBundle {
  uint64_t timetag = 0;
  std::vector<DecodedMessage> messages;
};

// The datagram as one bundle of messages. Fails the current test (REQUIRE) when it is
// not a well-formed bundle of messages with i, f and s arguments.
DecodedBundle Decode(const std::vector<uint8_t>& datagram);

}  // namespace depthcap::osc::testing
