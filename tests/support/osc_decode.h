// Test helper: datagrams decoded into plain values the tests compare.
//
// Decode is a strict OSC 1.0 reader written for the tests from the specification (not
// from lib/osc): it fails the test on any padding byte that is not zero, an element
// size that is not the element's, a missing ',' or an argument past the end.
// DecodeWithOscpack reads the same (a bundle or a plain message) with oscpack's parser (ReceivedPacket), where that
// works: x86-64 only (Debian's oscpack asserts on arm64, see lib/osc/messages.h).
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
  bool operator==(const DecodedMessage&) const = default;
};

struct DecodedBundle {
  bool bundle = true;  // false: the datagram was one plain message (timetag 0)
  uint64_t timetag = 0;
  std::vector<DecodedMessage> messages;
  bool operator==(const DecodedBundle&) const = default;
};

// The datagram as one bundle of messages with i, f and s arguments (REQUIREs it).
DecodedBundle Decode(const std::vector<uint8_t>& datagram);
// A bundle as Decode reads it, or one plain message (bundle = false).
DecodedBundle DecodePacket(const std::vector<uint8_t>& datagram);

#if defined(__x86_64__)
#define DEPTHCAP_TEST_OSCPACK_PARSER 1
DecodedBundle DecodeWithOscpack(const std::vector<uint8_t>& datagram);
#endif

}  // namespace depthcap::osc::testing
