// The daemon's signals, read as data: SIGTERM/SIGINT (stop) and SIGHUP (reload) are
// blocked and arrive through a signalfd that the main loop polls with a time-out,
// so no work ever runs in a signal handler.
//
// Create() blocks the signals in the calling thread; threads started afterwards
// inherit that mask, so create the SignalSet in main() before any other thread
// (the capture thread, OpenNI2's). The signals stay blocked after the SignalSet is
// destroyed (a pending SIGTERM must not kill the process on the way out).
//
// Thread-safety: one thread waits; fd() may be handed to a poll loop of one's own.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include <signal.h>

#include "lib/core/status.h"

namespace depthcap {

class SignalSet {
 public:
  // Blocks `signals` and opens a signalfd for them. IOError when the OS refuses.
  static Result<std::unique_ptr<SignalSet>> Create(std::initializer_list<int> signals = {SIGHUP, SIGTERM, SIGINT});
  ~SignalSet();
  SignalSet(const SignalSet&) = delete;
  SignalSet& operator=(const SignalSet&) = delete;

  // The next pending signal's number; waits up to `timeout_ms` (0 = only look,
  // -1 = without limit). Nothing when the time ran out or a wait was interrupted.
  std::optional<int> Wait(int timeout_ms);

  // Readable when a signal is pending (non-blocking), for an outer poll(2).
  int fd() const { return fd_; }

 private:
  explicit SignalSet(int fd) : fd_(fd) {}
  int fd_;
};

// SIGPIPE ignored: a send to a vanished receiver is an error return, not death.
void IgnoreBrokenPipe();

// "SIGHUP", "SIGTERM", ...; "signal N" for others.
std::string SignalName(int signo);

}  // namespace depthcap
