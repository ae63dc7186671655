#include <catch2/catch.hpp>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "platform/systemd/notify.h"
#include "tests/platform/systemd/temp_dir.h"

using namespace depthcap;

namespace {

// A datagram socket standing in for systemd's notification socket; sets
// NOTIFY_SOCKET to it for its lifetime.
class FakeNotifySocket {
 public:
  FakeNotifySocket() {
    REQUIRE(!dir_.path().empty());
    const std::string path = dir_.path() + "/notify";
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    REQUIRE(fd_ >= 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    REQUIRE(path.size() < sizeof(address.sun_path));
    std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
    REQUIRE(bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0);
    REQUIRE(setenv("NOTIFY_SOCKET", path.c_str(), 1) == 0);
  }
  ~FakeNotifySocket() {
    unsetenv("NOTIFY_SOCKET");
    close(fd_);
  }

  // The next datagram, or "<none>" when none arrives within 5 s.
  std::string Next() {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 5000) != 1) return "<none>";
    char buffer[4096];
    const ssize_t n = recv(fd_, buffer, sizeof(buffer), 0);
    return n < 0 ? "<error>" : std::string(buffer, static_cast<size_t>(n));
  }
  // Whether a datagram is waiting right now.
  bool Pending() {
    pollfd p{fd_, POLLIN, 0};
    return poll(&p, 1, 0) == 1;
  }

 private:
  testing::TempDir dir_;
  int fd_ = -1;
};

uint64_t MonotonicUsec() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<uint64_t>(now.tv_sec) * 1000000u + static_cast<uint64_t>(now.tv_nsec) / 1000u;
}

}  // namespace

TEST_CASE("Notifier sends exactly the protocol's datagrams to NOTIFY_SOCKET", "[systemd]") {
  FakeNotifySocket socket;
  Notifier notifier;
  CHECK(Notifier::Enabled());
  REQUIRE(notifier.Ready().ok());
  CHECK(socket.Next() == "READY=1");
  REQUIRE(notifier.Status("streaming to 2 targets, 30 fps").ok());
  CHECK(socket.Next() == "STATUS=streaming to 2 targets, 30 fps");
  REQUIRE(notifier.Watchdog().ok());
  CHECK(socket.Next() == "WATCHDOG=1");
  REQUIRE(notifier.Stopping().ok());
  CHECK(socket.Next() == "STOPPING=1");
  REQUIRE(notifier.ExtendTimeout(std::chrono::seconds(20)).ok());
  CHECK(socket.Next() == "EXTEND_TIMEOUT_USEC=20000000");
  CHECK_FALSE(socket.Pending());
}

TEST_CASE("Reloading carries MONOTONIC_USEC from CLOCK_MONOTONIC", "[systemd]") {
  FakeNotifySocket socket;
  Notifier notifier;
  const uint64_t before = MonotonicUsec();
  REQUIRE(notifier.Reloading().ok());
  const uint64_t after = MonotonicUsec();
  const std::string datagram = socket.Next();
  const std::string head = "RELOADING=1\nMONOTONIC_USEC=";
  REQUIRE(datagram.rfind(head, 0) == 0);
  const std::string digits = datagram.substr(head.size());
  REQUIRE(!digits.empty());
  CHECK(digits.find_first_not_of("0123456789") == std::string::npos);
  const uint64_t stamp = std::strtoull(digits.c_str(), nullptr, 10);
  CHECK(stamp >= before);
  CHECK(stamp <= after);
}

TEST_CASE("A status text cannot inject another assignment", "[systemd]") {
  FakeNotifySocket socket;
  Notifier notifier;
  REQUIRE(notifier.Status("camera lost\nREADY=1").ok());
  CHECK(socket.Next() == "STATUS=camera lost READY=1");
}

TEST_CASE("Without NOTIFY_SOCKET every call is a harmless no-op", "[systemd]") {
  unsetenv("NOTIFY_SOCKET");
  Notifier notifier;
  CHECK_FALSE(Notifier::Enabled());
  CHECK(notifier.Ready().ok());
  CHECK(notifier.Status("x").ok());
  CHECK(notifier.Watchdog().ok());
  CHECK(notifier.Reloading().ok());
  CHECK(notifier.Stopping().ok());
}

TEST_CASE("A NOTIFY_SOCKET nobody listens on is an IOError naming it", "[systemd]") {
  testing::TempDir dir;
  const std::string path = dir.path() + "/nobody";
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  const Status s = Notifier().Ready();
  unsetenv("NOTIFY_SOCKET");
  CHECK(s.code() == StatusCode::kIOError);
  CHECK(s.message().find(path) != std::string::npos);
}

TEST_CASE("WatchdogInterval reads WATCHDOG_USEC for this process only", "[systemd]") {
  const std::string self = std::to_string(getpid());
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
  CHECK(Notifier::WatchdogInterval().count() == 0);

  setenv("WATCHDOG_USEC", "10000000", 1);
  CHECK(Notifier::WatchdogInterval() == std::chrono::seconds(10));  // no PID: ours
  setenv("WATCHDOG_PID", self.c_str(), 1);
  CHECK(Notifier::WatchdogInterval() == std::chrono::seconds(10));
  const std::string other = std::to_string(getpid() + 1);
  setenv("WATCHDOG_PID", other.c_str(), 1);
  CHECK(Notifier::WatchdogInterval().count() == 0);  // meant for another process
  setenv("WATCHDOG_PID", self.c_str(), 1);
  setenv("WATCHDOG_USEC", "ten seconds", 1);
  CHECK(Notifier::WatchdogInterval().count() == 0);
  setenv("WATCHDOG_USEC", "0", 1);
  CHECK(Notifier::WatchdogInterval().count() == 0);
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
}
