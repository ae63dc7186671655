// OSC messages as values, their exact encoded sizes, and bundles packed under a size
// limit. Internal to lib/osc (the profiles build OscMessages; this writes the bytes,
// big-endian; messages.h says why not with oscpack).
//
// Sizes follow OSC 1.0: strings NUL-terminated and padded to 4 bytes, int32 and
// float32 4 bytes each, a bundle is "#bundle\0" + an 8-byte timetag + elements each
// prefixed by its int32 size.
//
// Thread-safety: pure functions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "lib/osc/messages.h"

namespace depthcap::osc {

using OscArg = std::variant<int32_t, float, std::string>;

struct OscMessage {
  std::string address;
  std::vector<OscArg> args;
};

// A run of messages that must travel in the same datagram (one joint's messages).
using OscGroup = std::vector<OscMessage>;

size_t PaddedStringSize(size_t length);                      // length + NUL, rounded up to 4
size_t EncodedSize(const OscMessage& m);                     // the message alone
size_t BundleSize(const std::vector<OscMessage>& messages);  // "#bundle", timetag, sized elements

// One bundle with timetag 1 holding `messages` in order.
Datagram EncodeBundle(const std::vector<OscMessage>& messages);
// `m` alone, as a datagram of its own (no bundle).
Datagram EncodeMessage(const OscMessage& m);

// Bundles of `header` followed by as many whole groups as fit, in order, each bundle
// strictly shorter than `limit` bytes; every bundle repeats `header`. With no groups,
// one bundle of the header. `set_part`, when given, is called on each bundle's header
// with (index, count) before encoding (for "part k of n" arguments).
// REQUIRES: header plus any single group fits under `limit`.
using PartSetter = void (*)(std::vector<OscMessage>* header, int32_t part, int32_t parts);
std::vector<Datagram> PackBundles(const std::vector<OscMessage>& header, const std::vector<OscGroup>& groups,
                                  size_t limit, PartSetter set_part = nullptr);

}  // namespace depthcap::osc
