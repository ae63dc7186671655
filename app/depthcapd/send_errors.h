// SendErrorLog: which OSC send failures the log hears about, so that a receiver that
// is down (port unreachable), a full socket buffer or a lost route is reported
// without flooding the journal at 30 frames a second.
//
// Per target: a failure after a quiet period (the first one ever, or one at least
// `period` after the last line) is logged at once, with the target and the reason
// (the OS's errno text); later ones are counted and summed up in one line per period
// ("N more send errors in the last 60 s; the last: ..."), from Due(). Flush() gives
// the summaries still pending (at stop).
//
// Times are passed in (steady clock), so tests need no waiting.
// Thread-safety: one thread (the service's).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap::daemon {

class SendErrorLog {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SendErrorLog(Clock::duration period = std::chrono::minutes(1)) : period_(period) {}

  // A failed send to `target` at `now`: the line to log now, or "" when it is only
  // counted for the next summary.
  std::string Failed(const std::string& target, const Status& error, Clock::time_point now);
  // The summaries whose period ended by `now` with failures counted, one per target.
  std::vector<std::string> Due(Clock::time_point now);
  // Every summary still pending, whatever the time.
  std::vector<std::string> Flush(Clock::time_point now);

 private:
  struct Target {
    Clock::time_point last_line;  // when a line was last logged for this target
    uint64_t pending = 0;         // failures since then, not yet logged
    std::string last_error;       // the last of them
  };
  std::string Summary(const std::string& name, Target* t, Clock::time_point now) const;

  Clock::duration period_;
  std::map<std::string, Target> targets_;
};

}  // namespace depthcap::daemon
