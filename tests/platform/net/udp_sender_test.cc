// UdpSender over real UDP on 127.0.0.1, against a receiving socket of the test's own
// (every wait bounded by poll time-outs). Multicast stays on this host: TTL 0 and the
// loopback interface.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "lib/osc/messages.h"
#include "platform/net/udp_sender.h"
#include "tests/support/osc_decode.h"
#include "tests/support/osc_fixture.h"

using namespace depthcap;

namespace {

constexpr int kWaitMs = 2000;

// A UDP socket bound to 127.0.0.1 on a port the kernel picks.
class Receiver {
 public:
  Receiver() {
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    REQUIRE(fd_ >= 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t len = sizeof a;
    REQUIRE(getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) == 0);
    port_ = ntohs(a.sin_port);
  }
  ~Receiver() { close(fd_); }
  Receiver(const Receiver&) = delete;
  Receiver& operator=(const Receiver&) = delete;

  uint16_t port() const { return port_; }
  int fd() const { return fd_; }

  // The next datagram, or nothing after `wait_ms`.
  std::optional<std::vector<uint8_t>> Receive(int wait_ms = kWaitMs) const {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, wait_ms) != 1) return std::nullopt;
    std::vector<uint8_t> buffer(65536);
    const ssize_t n = recv(fd_, buffer.data(), buffer.size(), 0);
    if (n < 0) return std::nullopt;
    buffer.resize(static_cast<size_t>(n));
    return buffer;
  }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

}  // namespace

TEST_CASE("osc udp: datagrams arrive whole and counted on 127.0.0.1", "[net]") {
  Receiver rx;
  Result<UdpSender> tx = UdpSender::Open("127.0.0.1", rx.port());
  REQUIRE(tx.ok());
  CHECK(tx->target() == "127.0.0.1:" + std::to_string(rx.port()));
  CHECK(tx->resolved() == "127.0.0.1:" + std::to_string(rx.port()));
  CHECK_FALSE(tx->multicast());
  for (uint8_t k = 0; k < 5; ++k) {
    const std::vector<uint8_t> d(100u + k, k);
    REQUIRE(tx->Send(d).ok());
    const std::optional<std::vector<uint8_t>> got = rx.Receive();
    REQUIRE(got.has_value());
    CHECK(*got == d);
  }
  CHECK(tx->counters().sent == 5);
  CHECK(tx->counters().dropped == 0);
  CHECK(tx->counters().failed == 0);
}

TEST_CASE("osc udp: encoded frames go through the socket and decode on the other side", "[net][osc]") {
  Receiver rx;
  Result<UdpSender> tx = UdpSender::Open("localhost", rx.port());  // /etc/hosts, no DNS
  REQUIRE(tx.ok());
  CHECK(tx->resolved() == "127.0.0.1:" + std::to_string(rx.port()));
  osc::Encoder enc(osc::TargetFormat{});
  size_t sent = 0;
  for (int k = 0; k < 10; ++k) {
    for (const osc::Datagram& d : enc.EncodeFrame(osc::testing::FixtureFrame(k, 10))) {
      REQUIRE(tx->Send(d).ok());
      ++sent;
    }
  }
  std::vector<int32_t> frames;
  for (size_t i = 0; i < sent; ++i) {
    const std::optional<std::vector<uint8_t>> got = rx.Receive();
    REQUIRE(got.has_value());
    const osc::testing::DecodedBundle b = osc::testing::Decode(*got);
    if (b.messages[0].address == "/depthcap/user/1/frame") frames.push_back(b.messages[0].Int(0));
  }
  CHECK(frames == std::vector<int32_t>{1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009});
}

TEST_CASE("osc udp: sending into a receiver that never reads never blocks, what is not sent is counted", "[net]") {
  Receiver rx;  // never read until the end
  UdpOptions opts;
  opts.send_buffer_bytes = 4096;
  Result<UdpSender> tx = UdpSender::Open("127.0.0.1", rx.port(), opts);
  REQUIRE(tx.ok());
  // Loopback hands each datagram to the receiver's queue at once; once that is full the
  // kernel drops silently (Linux rarely reports EAGAIN for UDP, so the Busy path is
  // seldom taken here). Either way Send returns at once. Bounded: 20000 sends.
  const std::vector<uint8_t> d(1400, 0x5a);
  int busy = 0;
  for (int i = 0; i < 20000; ++i) {
    const Status s = tx->Send(d);
    if (!s.ok()) {
      CHECK(s.code() == StatusCode::kBusy);
      CHECK(s.message().find("127.0.0.1:" + std::to_string(rx.port())) != std::string::npos);
      ++busy;
    }
  }
  const UdpCounters& c = tx->counters();
  CHECK(c.sent + c.dropped == 20000);
  CHECK(c.dropped == static_cast<uint64_t>(busy));
  CHECK(c.failed == 0);
  CHECK(rx.Receive().has_value());  // what fit arrived
}

TEST_CASE("osc udp: bad targets are named with host:port and the reason", "[net]") {
  Result<UdpSender> r = UdpSender::Open("127.0.0.1", 0);
  REQUIRE(!r.ok());
  CHECK(r.status().code() == StatusCode::kInvalidArgument);
  CHECK(r.status().message().find("127.0.0.1:0") != std::string::npos);

  r = UdpSender::Open("bad host!", 9000);
  REQUIRE(!r.ok());
  CHECK(r.status().code() == StatusCode::kInvalidArgument);
  CHECK(r.status().message().find("bad host!:9000") != std::string::npos);
  CHECK(r.status().message().find("not a host name") != std::string::npos);

  r = UdpSender::Open("", 9000);
  REQUIRE(!r.ok());

  r = UdpSender::Open("::1", 9000);
  REQUIRE(!r.ok());
  CHECK(r.status().code() == StatusCode::kNotSupported);
  CHECK(r.status().message() == "osc target ::1:9000: '::1' looks like an IPv6 address; only IPv4 is supported");
  // (A name that does not resolve is NotFound; not tested: it would ask a DNS server.)
}

TEST_CASE("osc udp: multicast options: TTL range, interface address, interface only for groups", "[net]") {
  UdpOptions opts;
  opts.multicast_ttl = 256;
  Result<UdpSender> r = UdpSender::Open("239.255.0.1", 9000, opts);
  REQUIRE(!r.ok());
  CHECK(r.status().code() == StatusCode::kInvalidArgument);
  CHECK(r.status().message() == "osc target 239.255.0.1:9000: multicast TTL 256 is outside 0..255");
  opts.multicast_ttl = -1;
  CHECK(!UdpSender::Open("239.255.0.1", 9000, opts).ok());

  opts = {};
  opts.multicast_interface = "eth0";
  r = UdpSender::Open("239.255.0.1", 9000, opts);
  REQUIRE(!r.ok());
  CHECK(r.status().message().find("multicast interface 'eth0' is not an IPv4 address") != std::string::npos);

  opts.multicast_interface = "127.0.0.1";
  r = UdpSender::Open("127.0.0.1", 9000, opts);
  REQUIRE(!r.ok());
  CHECK(r.status().message().find("is not a multicast group") != std::string::npos);
}

TEST_CASE("osc udp: a multicast group on the loopback interface with TTL 0 reaches a member on this host", "[net]") {
  // The member: bound to the group's port, joined on 127.0.0.1.
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  REQUIRE(fd >= 0);
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  socklen_t len = sizeof a;
  REQUIRE(getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0);
  const uint16_t port = ntohs(a.sin_port);
  ip_mreq join{};
  inet_pton(AF_INET, "239.255.77.1", &join.imr_multiaddr);
  inet_pton(AF_INET, "127.0.0.1", &join.imr_interface);
  const bool joined = setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) == 0;

  UdpOptions opts;
  opts.multicast_ttl = 0;
  opts.multicast_interface = "127.0.0.1";
  Result<UdpSender> tx = UdpSender::Open("239.255.77.1", port, opts);
#if defined(DEPTHCAP_TESTS_RUN_UNDER_EMULATOR)
  // qemu's user-mode emulation (7.2) does not translate IP_MULTICAST_IF: ENOPROTOOPT.
  if (!tx.ok() && tx.status().message().find("IP_MULTICAST_IF") != std::string::npos) {
    WARN("under qemu: " << tx.status().ToString() << " (not emulated): multicast not checked");
    close(fd);
    return;
  }
#endif
  INFO(tx.status().ToString());
  REQUIRE(tx.ok());
  CHECK(tx->multicast());
  const std::vector<uint8_t> d = {'#', 'b', 'u', 'n'};
  const Status s = tx->Send(d);
  if (!joined || !s.ok()) {
    WARN("loopback multicast unavailable here (join: " << (joined ? "ok" : std::strerror(errno))
                                                       << ", send: " << s.ToString() << "): delivery not checked");
  } else {
    pollfd p{fd, POLLIN, 0};
    REQUIRE(poll(&p, 1, kWaitMs) == 1);
    std::vector<uint8_t> got(64);
    const ssize_t n = recv(fd, got.data(), got.size(), 0);
    REQUIRE(n == 4);
    got.resize(4);
    CHECK(got == d);
  }
  close(fd);
}

TEST_CASE("osc udp: a sender moves and closes its socket once", "[net]") {
  Receiver rx;
  Result<UdpSender> r = UdpSender::Open("127.0.0.1", rx.port());
  REQUIRE(r.ok());
  UdpSender a = std::move(r).value();
  UdpSender b = std::move(a);
  REQUIRE(b.Send({1, 2, 3}).ok());
  CHECK(rx.Receive().has_value());
  CHECK(!a.Send({1}).ok());  // NOLINT: moved-from sends fail, never crash
  CHECK(a.counters().failed == 1);
}

TEST_CASE("osc udp: a port nothing listens on is reported as refused and counted as failed", "[net]") {
  uint16_t port = 0;
  {
    Receiver gone;  // a port that was free a moment ago; closed again before sending
    port = gone.port();
  }
  Result<UdpSender> tx = UdpSender::Open("127.0.0.1", port);
  REQUIRE(tx.ok());
  // The first datagram goes out; the kernel's ICMP port unreachable makes a later
  // send fail (at once on loopback; a few tries at most).
  const std::vector<uint8_t> d(64, 7);
  std::optional<Status> refused;
  for (int i = 0; i < 20 && !refused; ++i) {
    Status s = tx->Send(d);
    if (!s.ok()) refused = s;
    if (!refused) poll(nullptr, 0, 10);
  }
  REQUIRE(refused.has_value());
  CHECK(refused->code() == StatusCode::kIOError);
  CHECK(refused->message().find("127.0.0.1:" + std::to_string(port)) != std::string::npos);
  CHECK(refused->message().find(std::strerror(ECONNREFUSED)) != std::string::npos);
  CHECK(refused->message().find("is the receiver running?") != std::string::npos);
  CHECK(tx->counters().failed >= 1);
  CHECK(tx->counters().dropped == 0);
}
