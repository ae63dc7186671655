#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <set>

#include "platform/systemd/signals.h"

using namespace depthcap;

TEST_CASE("A raised SIGHUP is read back by Wait", "[systemd]") {
  auto signals = SignalSet::Create();
  REQUIRE(signals.ok());
  SignalSet& set = **signals;
  CHECK_FALSE(set.Wait(0).has_value());
  REQUIRE(raise(SIGHUP) == 0);  // blocked: pending, not delivered
  const std::optional<int> got = set.Wait(5000);
  REQUIRE(got.has_value());
  CHECK(*got == SIGHUP);
  CHECK_FALSE(set.Wait(0).has_value());  // consumed
}

TEST_CASE("SIGTERM and SIGINT sent to the process arrive too, each once", "[systemd]") {
  auto signals = SignalSet::Create();
  REQUIRE(signals.ok());
  SignalSet& set = **signals;
  REQUIRE(kill(getpid(), SIGTERM) == 0);
  REQUIRE(kill(getpid(), SIGINT) == 0);
  std::multiset<int> got;
  for (int i = 0; i < 2; ++i) {
    const std::optional<int> s = set.Wait(5000);
    REQUIRE(s.has_value());
    got.insert(*s);
  }
  CHECK(got == std::multiset<int>{SIGINT, SIGTERM});
  CHECK_FALSE(set.Wait(0).has_value());
}

TEST_CASE("Wait returns nothing when no signal comes within the time-out", "[systemd]") {
  auto signals = SignalSet::Create({SIGUSR1});
  REQUIRE(signals.ok());
  CHECK_FALSE((*signals)->Wait(50).has_value());
  REQUIRE(raise(SIGUSR1) == 0);
  CHECK((*signals)->Wait(5000) == SIGUSR1);
}

TEST_CASE("Signal names", "[systemd]") {
  CHECK(SignalName(SIGHUP) == "SIGHUP");
  CHECK(SignalName(SIGTERM) == "SIGTERM");
  CHECK(SignalName(SIGINT) == "SIGINT");
  CHECK(SignalName(64) == "signal 64");
}

TEST_CASE("SIGPIPE can be ignored", "[systemd]") {
  IgnoreBrokenPipe();
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  close(fds[0]);
  const char byte = 'x';
  CHECK(write(fds[1], &byte, 1) == -1);  // EPIPE instead of death
  close(fds[1]);
}
