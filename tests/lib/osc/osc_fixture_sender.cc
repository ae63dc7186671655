// osc_fixture_sender: sends the fixed test sequence (tests/support/osc_fixture.h) in one
// profile to a loopback port, for receivers we did not write (receivers_test.py).
//
//   osc_fixture_sender --port N [--profile depthcap|osceleton|touchdesigner]
//                      [--units mm|m|normalised] [--mirror] [--frames N] [--gap-ms N]
//
// Sequence: enter (user 1), N frames, one heartbeat, leave. Loopback only: the host
// is always 127.0.0.1. Exit 0 when every datagram was sent, 1 otherwise, 2 on bad use.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "lib/osc/messages.h"
#include "platform/net/udp_sender.h"
#include "tests/support/osc_fixture.h"

using namespace depthcap;

namespace {

int Usage(const char* why) {
  std::fprintf(stderr, "osc_fixture_sender: %s\n", why);
  std::fprintf(stderr,
               "usage: osc_fixture_sender --port N [--profile P] [--units U] [--mirror] [--frames N] [--gap-ms N]\n");
  return 2;
}

bool ParseInt(const char* s, long lo, long hi, long* out) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || v < lo || v > hi) return false;
  *out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  osc::TargetFormat format;
  long port = 0, frames = 20, gap_ms = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--mirror") {
      format.mirror = true;
      continue;
    }
    if (v == nullptr) return Usage("an option needs a value");
    ++i;
    if (a == "--port") {
      if (!ParseInt(v, 1, 65535, &port)) return Usage("--port: expected 1..65535");
    } else if (a == "--frames") {
      if (!ParseInt(v, 1, 10000, &frames)) return Usage("--frames: expected 1..10000");
    } else if (a == "--gap-ms") {
      if (!ParseInt(v, 0, 1000, &gap_ms)) return Usage("--gap-ms: expected 0..1000");
    } else if (a == "--profile") {
      const Result<osc::Profile> p = osc::ParseProfile(v);
      if (!p.ok()) return Usage(p.status().message().c_str());
      format.profile = *p;
    } else if (a == "--units") {
      const Result<osc::Units> u = osc::ParseUnits(v);
      if (!u.ok()) return Usage(u.status().message().c_str());
      format.units = *u;
    } else {
      return Usage(("unknown option " + std::string(a)).c_str());
    }
  }
  if (port == 0) return Usage("--port is required");

  Result<UdpSender> sender = UdpSender::Open("127.0.0.1", static_cast<uint16_t>(port));
  if (!sender.ok()) {
    std::fprintf(stderr, "osc_fixture_sender: %s\n", sender.status().ToString().c_str());
    return 1;
  }
  osc::Encoder encoder(format);
  int failures = 0;
  auto send = [&](const std::vector<osc::Datagram>& datagrams) {
    for (const osc::Datagram& d : datagrams) {
      const Status s = sender->Send(d);
      if (!s.ok()) {
        std::fprintf(stderr, "osc_fixture_sender: %s\n", s.ToString().c_str());
        ++failures;
      }
    }
  };
  const int n = static_cast<int>(frames);
  send(encoder.EncodeEvent(1, osc::UserEvent::kEnter));
  for (int k = 0; k < n; ++k) {
    send(encoder.EncodeFrame(osc::testing::FixtureFrame(k, n)));
    std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms));
  }
  send(encoder.EncodeStatus({30.0, "streaming", "fixture.db", static_cast<uint64_t>(n), 0, 1.5, 0, 1, 0}));
  send(encoder.EncodeEvent(1, osc::UserEvent::kLeave));
  std::printf("osc_fixture_sender: %s profile, %d frames: %llu datagrams sent to 127.0.0.1:%ld, %d failed\n",
              osc::ProfileName(format.profile), n, static_cast<unsigned long long>(sender->counters().sent), port,
              failures);
  return failures == 0 ? 0 : 1;
}
