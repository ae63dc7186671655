// The service manager's notification protocol (sd_notify, libsystemd): readiness,
// status text for `systemctl status`, the watchdog, reload and stop.
//
// Every call is a no-op returning OK when NOTIFY_SOCKET is not set (a terminal, a
// test, a service manager that is not systemd). A failed send is an IOError the
// daemon may log and otherwise ignore: systemd acts on what arrives, not on us.
//
// Protocol facts the daemon relies on:
//   Ready()      "READY=1": send only when the camera, database and targets are up.
//   Status(t)    "STATUS=t": one line shown by `systemctl status depthcapd`.
//   Watchdog()   "WATCHDOG=1": at least every WatchdogInterval() / 2, and only while
//                frames really flow, so a hung capture gets the service restarted.
//   Reloading()  "RELOADING=1\nMONOTONIC_USEC=<CLOCK_MONOTONIC in µs>" at the start of
//                a reload (systemd 253+ wants the timestamp; 252 ignores it), then
//                Ready() again when it is done.
//   Stopping()   "STOPPING=1" when shutting down.
//
// Thread-safety: every method may be called from any thread (each call opens its
// own socket inside libsystemd).
#pragma once

#include <chrono>
#include <string_view>

#include "lib/core/status.h"

namespace depthcap {

class Notifier {
 public:
  // True when NOTIFY_SOCKET is set: a service manager is listening.
  static bool Enabled();

  ::depthcap::Status Ready();
  // Newlines in `text` become spaces (a newline would start another assignment).
  ::depthcap::Status Status(std::string_view text);
  ::depthcap::Status Watchdog();
  ::depthcap::Status Reloading();
  ::depthcap::Status Stopping();
  // "EXTEND_TIMEOUT_USEC=": asks for more time for the current start, reload or stop
  // (a large database loading).
  ::depthcap::Status ExtendTimeout(std::chrono::microseconds more);

  // The watchdog interval systemd set for this process (WatchdogSec=: WATCHDOG_USEC,
  // with WATCHDOG_PID naming this process when set); 0 when there is no watchdog
  // or the variables are malformed.
  static std::chrono::microseconds WatchdogInterval();

  // Sends `message` as is ("KEY=value" lines). Public for the rare assignment
  // without a method of its own.
  static ::depthcap::Status Send(const std::string& message);
};

}  // namespace depthcap
