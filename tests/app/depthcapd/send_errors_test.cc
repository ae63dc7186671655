// SendErrorLog: the first failure of a target at once, the rest in one summary per
// period, a failure after a quiet period at once again. Times are made up (no waits).
#include <catch2/catch.hpp>

#include "app/depthcapd/send_errors.h"

using namespace depthcap;
using namespace depthcap::daemon;
using namespace std::chrono_literals;

TEST_CASE("send errors: the first is logged with the target and reason, the rest once a minute", "[daemon]") {
  SendErrorLog log;
  const SendErrorLog::Clock::time_point t0{};
  const Status refused = Status::IOError("osc target 127.0.0.1:9000: send: Connection refused");
  const std::string first = log.Failed("studio", refused, t0 + 1s);
  CHECK(first ==
        "target studio: send failed: I/O error: osc target 127.0.0.1:9000: send: Connection refused "
        "(further send errors to it: one summary per 60 s)");
  // 30 a second for the next minute: counted, not logged.
  size_t logged = 0;
  for (int i = 1; i <= 1799; ++i) logged += !log.Failed("studio", refused, t0 + 1s + i * 33ms).empty();
  CHECK(logged == 0);
  CHECK(log.Due(t0 + 30s).empty());
  // Another target has its own first line.
  CHECK_FALSE(log.Failed("patch", Status::Busy("osc target 10.0.0.2:7110: socket buffer full"), t0 + 2s).empty());
  const std::vector<std::string> due = log.Due(t0 + 61s);
  REQUIRE(due.size() == 1);
  CHECK(due[0] ==
        "target studio: 1799 more send errors in the last 60 s; the last: I/O error: osc target "
        "127.0.0.1:9000: send: Connection refused");
  CHECK(log.Due(t0 + 62s).empty());
  // Quiet for over a minute, then a failure: logged at once again.
  CHECK_FALSE(log.Failed("studio", refused, t0 + 200s).empty());
  CHECK(log.Failed("studio", refused, t0 + 201s).empty());
  const std::vector<std::string> flushed = log.Flush(t0 + 202s);
  REQUIRE(flushed.size() == 1);
  CHECK(flushed[0].rfind("target studio: 1 more send error in the last 2 s", 0) == 0);
  CHECK(log.Flush(t0 + 203s).empty());
}
