#include "lib/osc/packet.h"

#include <bit>
#include <cassert>

namespace depthcap::osc {
namespace {

constexpr size_t kBundleHeaderBytes = 16;  // "#bundle\0" + 8-byte timetag
constexpr size_t kElementSizeBytes = 4;

size_t ArgSize(const OscArg& a) {
  if (const auto* s = std::get_if<std::string>(&a)) return PaddedStringSize(s->size());
  return 4;
}

// Big-endian OSC 1.0 values appended to a datagram.
void PutU32(Datagram* out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<uint8_t>(v >> shift));
}

void PutString(Datagram* out, const std::string& s) {
  out->insert(out->end(), s.begin(), s.end());
  out->resize(out->size() + PaddedStringSize(s.size()) - s.size(), 0);  // NUL, then zeros to 4
}

char TypeTag(const OscArg& a) {
  if (std::holds_alternative<int32_t>(a)) return 'i';
  if (std::holds_alternative<float>(a)) return 'f';
  return 's';
}

void PutMessage(Datagram* out, const OscMessage& m) {
  PutString(out, m.address);
  std::string tags = ",";
  for (const OscArg& a : m.args) tags += TypeTag(a);
  PutString(out, tags);
  for (const OscArg& a : m.args) {
    if (const auto* i = std::get_if<int32_t>(&a)) {
      PutU32(out, static_cast<uint32_t>(*i));
    } else if (const auto* f = std::get_if<float>(&a)) {
      PutU32(out, std::bit_cast<uint32_t>(*f));
    } else {
      PutString(out, std::get<std::string>(a));
    }
  }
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
  Datagram out;
  out.reserve(BundleSize(messages));
  PutString(&out, "#bundle");
  PutU32(&out, 0);  // timetag 1: "immediately"
  PutU32(&out, 1);
  for (const OscMessage& m : messages) {
    PutU32(&out, static_cast<uint32_t>(EncodedSize(m)));
    PutMessage(&out, m);
  }
  assert(out.size() == BundleSize(messages));
  return out;
}

Datagram EncodeMessage(const OscMessage& m) {
  Datagram out;
  out.reserve(EncodedSize(m));
  PutMessage(&out, m);
  assert(out.size() == EncodedSize(m));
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
