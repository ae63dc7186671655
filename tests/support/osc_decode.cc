#include "tests/support/osc_decode.h"

#include <catch2/catch.hpp>

#include <cstring>

#if defined(DEPTHCAP_TEST_OSCPACK_PARSER)
#include <osc/OscReceivedElements.h>
#endif

namespace depthcap::osc::testing {
namespace {

class Reader {
 public:
  Reader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  size_t left() const { return n_ - i_; }

  uint32_t U32() {
    REQUIRE(left() >= 4);
    const uint32_t v =
        (uint32_t{p_[i_]} << 24) | (uint32_t{p_[i_ + 1]} << 16) | (uint32_t{p_[i_ + 2]} << 8) | p_[i_ + 3];
    i_ += 4;
    return v;
  }

  std::string String() {
    size_t end = i_;
    while (end < n_ && p_[end] != 0) ++end;
    REQUIRE(end < n_);  // NUL-terminated
    std::string s(reinterpret_cast<const char*>(p_ + i_), end - i_);
    const size_t padded = (s.size() + 4) & ~size_t{3};
    REQUIRE(left() >= padded);
    for (size_t k = i_ + s.size(); k < i_ + padded; ++k) REQUIRE(p_[k] == 0);  // zero padding
    i_ += padded;
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_;
  size_t i_ = 0;
};

DecodedMessage ReadMessage(const uint8_t* p, size_t n) {
  Reader r(p, n);
  DecodedMessage m;
  m.address = r.String();
  REQUIRE(m.address.size() > 1);
  REQUIRE(m.address[0] == '/');
  const std::string tags = r.String();
  REQUIRE(!tags.empty());
  REQUIRE(tags[0] == ',');
  m.tags = tags.substr(1);
  for (char t : m.tags) {
    if (t == 'i') {
      m.args.emplace_back(static_cast<int32_t>(r.U32()));
    } else if (t == 'f') {
      const uint32_t bits = r.U32();
      float f = 0;
      std::memcpy(&f, &bits, sizeof f);
      m.args.emplace_back(f);
    } else {
      REQUIRE(t == 's');
      m.args.emplace_back(r.String());
    }
  }
  REQUIRE(r.left() == 0);  // the element size was exactly the message's
  return m;
}

}  // namespace

DecodedBundle Decode(const std::vector<uint8_t>& datagram) {
  REQUIRE(datagram.size() % 4 == 0);
  Reader r(datagram.data(), datagram.size());
  REQUIRE(r.String() == "#bundle");
  DecodedBundle b;
  b.timetag = uint64_t{r.U32()} << 32;
  b.timetag |= r.U32();
  size_t at = 16;
  while (at < datagram.size()) {
    Reader sizes(datagram.data() + at, datagram.size() - at);
    const uint32_t size = sizes.U32();
    REQUIRE(size % 4 == 0);
    REQUIRE(size > 0);
    REQUIRE(size <= datagram.size() - at - 4);
    b.messages.push_back(ReadMessage(datagram.data() + at + 4, size));
    at += 4 + size;
  }
  return b;
}

DecodedBundle DecodePacket(const std::vector<uint8_t>& datagram) {
  if (datagram.size() >= 8 && std::memcmp(datagram.data(), "#bundle", 8) == 0) return Decode(datagram);
  REQUIRE(datagram.size() % 4 == 0);
  DecodedBundle b;
  b.bundle = false;
  b.messages.push_back(ReadMessage(datagram.data(), datagram.size()));
  return b;
}

#if defined(DEPTHCAP_TEST_OSCPACK_PARSER)
namespace {

DecodedMessage FromOscpack(const ::osc::ReceivedMessage& m) {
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
  return d;
}

}  // namespace

DecodedBundle DecodeWithOscpack(const std::vector<uint8_t>& datagram) {
  DecodedBundle out;
  try {
    const ::osc::ReceivedPacket packet(reinterpret_cast<const char*>(datagram.data()), datagram.size());
    if (packet.IsMessage()) {
      out.bundle = false;
      out.messages.push_back(FromOscpack(::osc::ReceivedMessage(packet)));
      return out;
    }
    const ::osc::ReceivedBundle bundle(packet);
    out.timetag = bundle.TimeTag();
    for (auto e = bundle.ElementsBegin(); e != bundle.ElementsEnd(); ++e) {
      REQUIRE(e->IsMessage());
      out.messages.push_back(FromOscpack(::osc::ReceivedMessage(*e)));
    }
  } catch (const ::osc::Exception& e) {
    FAIL("oscpack could not parse the datagram: " << e.what());
  }
  return out;
}
#endif

}  // namespace depthcap::osc::testing
