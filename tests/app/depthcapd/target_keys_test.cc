// The per-target OSC keys as the daemon reads them (lib/config): heartbeat,
// max_datagram, bundles, and units defaulting to the profile's own.
#include <catch2/catch.hpp>

#include "lib/config/daemon_config.h"

using namespace depthcap;

TEST_CASE("target keys: heartbeat, max_datagram and bundles are read, checked and written back", "[daemon][config]") {
  std::vector<ConfigDiagnostic> diagnostics;
  Result<DaemonConfig> c = ParseDaemonConfig(R"([[target]]
name = "quiet"
heartbeat = false
max_datagram = 9000
bundles = false

[[target]]
name = "plain"
profile = "osceleton"
)",
                                             "t.toml", &diagnostics);
  REQUIRE(c.ok());
  REQUIRE(c->targets.size() == 2);
  CHECK_FALSE(c->targets[0].heartbeat);
  CHECK(c->targets[0].max_datagram == 9000);
  CHECK_FALSE(c->targets[0].bundles);
  CHECK(c->targets[0].units.empty());  // the profile's own
  CHECK(c->targets[1].heartbeat);
  CHECK(c->targets[1].max_datagram == 1400);
  CHECK(c->targets[1].bundles);
  // Written back and read again: the same.
  Result<DaemonConfig> again = ParseDaemonConfig(DaemonConfigToToml(*c), "back.toml", nullptr);
  REQUIRE(again.ok());
  CHECK(*again == *c);

  Result<DaemonConfig> bad = ParseDaemonConfig("[[target]]\nmax_datagram = 100000\n", "bad.toml", nullptr);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message() == "bad.toml:2: target.0.max_datagram must be between 576 and 9000, not 100000");

  DaemonConfig o;
  REQUIRE(ApplyOverride(&o, "target.0.bundles=false").ok());
  CHECK_FALSE(o.targets[0].bundles);
  REQUIRE(ApplyOverride(&o, "target.0.units=mm").ok());
  REQUIRE(ApplyOverride(&o, "target.0.units=").ok());  // back to the profile's own
  CHECK(o.targets[0].units.empty());
  CHECK_FALSE(ApplyOverride(&o, "target.0.max_datagram=500").ok());
}
