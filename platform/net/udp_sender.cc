#include "platform/net/udp_sender.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace depthcap {
namespace {

// The one place errno becomes a Status for this file.
Status ErrnoStatus(const std::string& target, const char* what, int err) {
  return Status::IOError("osc target " + target + ": " + what + ": " + std::strerror(err));
}

bool IsHostName(const std::string& host) {
  if (host.empty() || host.size() > 253) return false;
  for (char c : host) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

Result<in_addr> Resolve(const std::string& host, uint16_t port, const std::string& target) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  const int rc = getaddrinfo(host.c_str(), service.c_str(), &hints, &found);
  if (rc == EAI_SYSTEM) return ErrnoStatus(target, "resolve", errno);
  if (rc != 0) {
    return Status::NotFound("osc target " + target + ": no IPv4 address for '" + host + "': " + gai_strerror(rc));
  }
  const in_addr a = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return a;
}

Status SetUp(int fd, const UdpOptions& opts, bool multicast, const std::string& target) {
  if (opts.send_buffer_bytes > 0 &&
      setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &opts.send_buffer_bytes, sizeof opts.send_buffer_bytes) != 0) {
    return ErrnoStatus(target, "SO_SNDBUF", errno);
  }
  if (!multicast) return Status::Ok();
  const auto ttl = static_cast<unsigned char>(opts.multicast_ttl);
  if (setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) != 0) {
    return ErrnoStatus(target, "IP_MULTICAST_TTL", errno);
  }
  const unsigned char loop = opts.multicast_loop ? 1 : 0;
  if (setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) != 0) {
    return ErrnoStatus(target, "IP_MULTICAST_LOOP", errno);
  }
  if (!opts.multicast_interface.empty()) {
    in_addr iface{};
    inet_pton(AF_INET, opts.multicast_interface.c_str(), &iface);  // checked by Open
    if (setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &iface, sizeof iface) != 0) {
      return ErrnoStatus(target, ("IP_MULTICAST_IF " + opts.multicast_interface).c_str(), errno);
    }
  }
  return Status::Ok();
}

}  // namespace

Result<UdpSender> UdpSender::Open(const std::string& host, uint16_t port, const UdpOptions& opts) {
  const std::string target = host + ":" + std::to_string(port);
  if (port == 0) return Status::InvalidArgument("osc target " + target + ": port 0 is not a destination");
  if (host.find(':') != std::string::npos) {
    return Status::NotSupported("osc target " + target + ": '" + host +
                                "' looks like an IPv6 address; only IPv4 is supported");
  }
  if (!IsHostName(host)) {
    return Status::InvalidArgument("osc target " + target + ": '" + host + "' is not a host name or IPv4 address");
  }
  if (opts.multicast_ttl < 0 || opts.multicast_ttl > 255) {
    return Status::InvalidArgument("osc target " + target + ": multicast TTL " + std::to_string(opts.multicast_ttl) +
                                   " is outside 0..255");
  }
  in_addr iface{};
  if (!opts.multicast_interface.empty() && inet_pton(AF_INET, opts.multicast_interface.c_str(), &iface) != 1) {
    return Status::InvalidArgument("osc target " + target + ": multicast interface '" + opts.multicast_interface +
                                   "' is not an IPv4 address (give the interface's address, e.g. 192.168.1.20)");
  }
  Result<in_addr> address = Resolve(host, port, target);
  if (!address.ok()) return address.status();
  const bool multicast = IN_MULTICAST(ntohl(address->s_addr));
  if (!multicast && !opts.multicast_interface.empty()) {
    return Status::InvalidArgument("osc target " + target + ": a multicast interface is given but " + host +
                                   " is not a multicast group (224.0.0.0 to 239.255.255.255)");
  }
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &address->s_addr, text, sizeof text);
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return ErrnoStatus(target, "socket", errno);
  const Status set_up = SetUp(fd, opts, multicast, target);
  if (!set_up.ok()) {
    close(fd);
    return set_up;
  }
  UdpSender sender(fd, target, std::string(text) + ":" + std::to_string(port), address->s_addr, htons(port), multicast);
  sender.Connect();  // when there is no route yet, Send tries again
  return sender;
}

void UdpSender::Connect() {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = port_be_;
  to.sin_addr.s_addr = address_be_;
  connected_ = connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0;
}

UdpSender::UdpSender(int fd, std::string target, std::string resolved, uint32_t address_be, uint16_t port_be,
                     bool multicast)
    : fd_(fd),
      target_(std::move(target)),
      resolved_(std::move(resolved)),
      address_be_(address_be),
      port_be_(port_be),
      multicast_(multicast) {}

UdpSender::UdpSender(UdpSender&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      target_(std::move(other.target_)),
      resolved_(std::move(other.resolved_)),
      address_be_(other.address_be_),
      port_be_(other.port_be_),
      multicast_(other.multicast_),
      connected_(other.connected_),
      counters_(other.counters_) {}

UdpSender& UdpSender::operator=(UdpSender&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    target_ = std::move(other.target_);
    resolved_ = std::move(other.resolved_);
    address_be_ = other.address_be_;
    port_be_ = other.port_be_;
    multicast_ = other.multicast_;
    connected_ = other.connected_;
    counters_ = other.counters_;
  }
  return *this;
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) close(fd_);
}

Status UdpSender::Send(const std::vector<uint8_t>& datagram) {
  if (!connected_) Connect();
  if (!connected_) {  // no route yet: sendto says why
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = port_be_;
    to.sin_addr.s_addr = address_be_;
    return Finish(datagram.size(), sendto(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                                          reinterpret_cast<const sockaddr*>(&to), sizeof to));
  }
  return Finish(datagram.size(), send(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_NOSIGNAL));
}

Status UdpSender::Finish(size_t size, ssize_t n) {
  const int err = n < 0 ? errno : EMSGSIZE;
  if (n >= 0 && static_cast<size_t>(n) == size) {
    ++counters_.sent;
    return Status::Ok();
  }
  if (err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS) {
    ++counters_.dropped;
    return Status::Busy("osc target " + target_ + ": socket buffer full, datagram of " + std::to_string(size) +
                        " bytes dropped");
  }
  ++counters_.failed;
  if (err == ECONNREFUSED) {
    // An ICMP port unreachable for an earlier datagram: nothing listens there (yet).
    return Status::IOError("osc target " + target_ + ": send: " + std::strerror(err) +
                           " (nothing listens on that port: is the receiver running?)");
  }
  return ErrnoStatus(target_, "send", err);
}

}  // namespace depthcap
