#include "platform/systemd/notify.h"

#include <systemd/sd-daemon.h>
#include <time.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace depthcap {

bool Notifier::Enabled() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  return socket != nullptr && *socket != '\0';
}

::depthcap::Status Notifier::Send(const std::string& message) {
  if (!Enabled()) return ::depthcap::Status::Ok();
  const int r = sd_notify(0, message.c_str());
  if (r < 0) {
    return ::depthcap::Status::IOError("sd_notify to " + std::string(std::getenv("NOTIFY_SOCKET")) + ": " +
                                       std::strerror(-r));
  }
  return ::depthcap::Status::Ok();
}

::depthcap::Status Notifier::Ready() { return Send("READY=1"); }

::depthcap::Status Notifier::Status(std::string_view text) {
  std::string line(text);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return Send("STATUS=" + line);
}

::depthcap::Status Notifier::Watchdog() { return Send("WATCHDOG=1"); }

::depthcap::Status Notifier::Reloading() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  const unsigned long long usec =
      static_cast<unsigned long long>(now.tv_sec) * 1000000ull + static_cast<unsigned long long>(now.tv_nsec) / 1000ull;
  return Send("RELOADING=1\nMONOTONIC_USEC=" + std::to_string(usec));
}

::depthcap::Status Notifier::Stopping() { return Send("STOPPING=1"); }

::depthcap::Status Notifier::ExtendTimeout(std::chrono::microseconds more) {
  return Send("EXTEND_TIMEOUT_USEC=" + std::to_string(more.count()));
}

std::chrono::microseconds Notifier::WatchdogInterval() {
  uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) <= 0) return std::chrono::microseconds(0);
  return std::chrono::microseconds(static_cast<int64_t>(usec));
}

}  // namespace depthcap
