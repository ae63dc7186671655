// ServiceManager: what the daemon tells its service manager (systemd's notify
// protocol in the daemon, a recorder in tests), and its logger.
// Thread-safety: called from the pipeline thread only (log: from any thread).
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace depthcap::daemon {

class ServiceManager {
 public:
  virtual ~ServiceManager() = default;
  virtual void Ready() = 0;                          // READY=1
  virtual void Status(const std::string& text) = 0;  // STATUS=...
  virtual void Watchdog() = 0;                       // WATCHDOG=1
  virtual void Stopping() = 0;                       // STOPPING=1
  virtual void Reloading() = 0;                      // RELOADING=1
  // The watchdog period asked for (WATCHDOG_USEC); zero = no watchdog.
  virtual std::chrono::microseconds WatchdogInterval() const = 0;
};

// syslog priorities, as journald reads them.
enum class LogPriority { kError = 3, kWarning = 4, kNotice = 5, kInfo = 6, kDebug = 7 };
using LogFn = std::function<void(LogPriority, const std::string&)>;

}  // namespace depthcap::daemon
