// UdpSender: datagrams to one IPv4 host:port (unicast or a multicast group), never
// blocking the caller.
//
// Open resolves the host once (getaddrinfo, IPv4 only; may wait for DNS, so call it
// outside the frame loop). Send never blocks: the socket is non-blocking, and a full
// socket buffer drops the datagram (counted, and reported as Busy) instead of waiting.
// Errors name host:port and the OS's reason ("osc target 10.0.0.5:9000: send: Network
// is unreachable"). The socket is connected to the destination (when a route exists;
// until then each Send tries again), so a receiver's host that answers with ICMP
// port unreachable makes a later Send fail with ECONNREFUSED ("Connection refused"),
// counted as failed: that datagram is not sent. UDP has no delivery otherwise:
// a host that drops datagrams silently is not noticed.
//
// Thread-safety: one thread at a time per UdpSender. Move-only; closes its socket.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

struct UdpOptions {
  // Apply when the host is a multicast group (224.0.0.0/4).
  int multicast_ttl = 1;            // hops, 0..255 (0: this host only, 1: the local network)
  std::string multicast_interface;  // IPv4 address of the interface to send from; empty = the route's
  bool multicast_loop = true;       // receivers on this host hear the group too
  int send_buffer_bytes = 0;        // SO_SNDBUF; 0 = the system's default
};

struct UdpCounters {
  uint64_t sent = 0;     // datagrams handed to the kernel whole
  uint64_t dropped = 0;  // not sent because the socket buffer was full
  uint64_t failed = 0;   // not sent for any other reason (refused, no route, too large)
};

class UdpSender {
 public:
  // A sender to host:port. InvalidArgument for a bad port (0), host or option (a TTL
  // outside 0..255, an interface that is not an IPv4 address, an interface for a
  // host that is not a multicast group); NotSupported for an IPv6 address; NotFound
  // when the name does not resolve to an IPv4 address; IOError when the socket cannot
  // be made or set up.
  static Result<UdpSender> Open(const std::string& host, uint16_t port, const UdpOptions& opts = {});

  UdpSender(UdpSender&& other) noexcept;
  UdpSender& operator=(UdpSender&& other) noexcept;
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  ~UdpSender();

  // OK when the whole datagram went to the kernel; Busy when the socket buffer was
  // full (dropped); IOError otherwise (for example a datagram too large for UDP).
  Status Send(const std::vector<uint8_t>& datagram);

  const UdpCounters& counters() const { return counters_; }
  // "host:port" as given to Open.
  const std::string& target() const { return target_; }
  // The resolved destination, "a.b.c.d:port".
  const std::string& resolved() const { return resolved_; }
  bool multicast() const { return multicast_; }

 private:
  UdpSender(int fd, std::string target, std::string resolved, uint32_t address_be, uint16_t port_be, bool multicast);
  void Connect();                         // sets connected_
  Status Finish(size_t size, ssize_t n);  // counts and reports one send's result

  int fd_ = -1;
  std::string target_;
  std::string resolved_;
  uint32_t address_be_ = 0;  // network byte order
  uint16_t port_be_ = 0;     // network byte order
  bool multicast_ = false;
  bool connected_ = false;
  UdpCounters counters_;
};

}  // namespace depthcap
