#include "lib/osc/packet.h"

#include <osc/OscOutboundPacketStream.h>

#include <cassert>
#include <cstring>

namespace depthcap::osc {
namespace {

constexpr size_t kBundleHeaderBytes = 16;  // "#bundle\0" + 8-byte timetag
constexpr size_t kElementSizeBytes = 4;
// oscpack checks capacity ahead of each argument; the exact size plus this margin
// always passes those checks, so the stream never throws.
constexpr size_t kWriterMargin = 64;

size_t ArgSize(const OscArg& a) {
  if (const auto* s = std::get_if<std::string>(&a)) return PaddedStringSize(s->size());
  return 4;
}

void WriteMessage(::osc::OutboundPacketStream* p, const OscMessage& m) {
  *p << ::osc::BeginMessage(m.address.c_str());
  for (const OscArg& a : m.args) {
    if (const auto* i = std::get_if<int32_t>(&a)) {
      *p << static_cast<::osc::int32>(*i);
    } else if (const auto* f = std::get_if<float>(&a)) {
      *p << *f;
    } else {
      *p << std::get<std::string>(a).c_str();
    }
  }
  *p << ::osc::EndMessage;
}

}  // namespace

size_t PaddedStringSize(size_t length) { return (length + 1 + 3) & ~size_t{3}; }

size_t EncodedSize(const OscMessage& m) {
  size_t n = PaddedStringSize(m.address.size()) + PaddedStringSize(m.args.size() + 1);  // ",iff..."
  for (const OscArg& a : m.args) n += ArgSize(a);
  return n;
}

size_t BundleSize(const std::vector<OscMessage>& messages) {
  size_t n = kBundleHeaderBytes;
  for (const OscMessage& m : messages) n += kElementSizeBytes + EncodedSize(m);
  return n;
}

Datagram EncodeBundle(const std::vector<OscMessage>& messages) {
  const size_t size = BundleSize(messages);
  std::vector<char> buffer(size + kWriterMargin);
  ::osc::OutboundPacketStream p(buffer.data(), buffer.size());
  p << ::osc::BeginBundle(1);
  for (const OscMessage& m : messages) WriteMessage(&p, m);
  p << ::osc::EndBundle;
  assert(p.Size() == size);
  Datagram out(p.Size());
  std::memcpy(out.data(), p.Data(), p.Size());
  return out;
}

std::vector<Datagram> PackBundles(const std::vector<OscMessage>& header, const std::vector<OscGroup>& groups,
                                  size_t limit, PartSetter set_part) {
  // First decide the split (sizes do not depend on the part numbers: int32s), then encode.
  const size_t header_size = BundleSize(header);
  std::vector<std::vector<size_t>> parts(1);
  size_t size = header_size;
  for (size_t g = 0; g < groups.size(); ++g) {
    size_t group_size = 0;
    for (const OscMessage& m : groups[g]) group_size += kElementSizeBytes + EncodedSize(m);
    assert(header_size + group_size < limit);
    if (size + group_size >= limit && !parts.back().empty()) {
      parts.emplace_back();
      size = header_size;
    }
    parts.back().push_back(g);
    size += group_size;
  }
  std::vector<Datagram> out;
  out.reserve(parts.size());
  for (size_t k = 0; k < parts.size(); ++k) {
    std::vector<OscMessage> messages = header;
    if (set_part) set_part(&messages, static_cast<int32_t>(k), static_cast<int32_t>(parts.size()));
    for (size_t g : parts[k]) messages.insert(messages.end(), groups[g].begin(), groups[g].end());
    out.push_back(EncodeBundle(messages));
  }
  return out;
}

}  // namespace depthcap::osc
