#include <catch2/catch.hpp>

#include "lib/config/daemon_config.h"

using namespace depthcap;

TEST_CASE("Overrides set section keys with the file's names and types", "[config]") {
  DaemonConfig c;
  REQUIRE(ApplyOverride(&c, "camera.uri=depthcap-virtual://synthetic?motion=wave").ok());
  CHECK(c.camera_uri == "depthcap-virtual://synthetic?motion=wave");
  REQUIRE(ApplyOverride(&c, "camera.realtime=false").ok());
  CHECK_FALSE(c.camera_realtime);
  REQUIRE(ApplyOverride(&c, "matching.window=12").ok());
  CHECK(c.window == 12);
  REQUIRE(ApplyOverride(&c, "output.heartbeat_hz=0").ok());
  CHECK(c.heartbeat_hz == 0.0);
  REQUIRE(ApplyOverride(&c, "camera.reconnect_max_s=2.5").ok());
  CHECK(c.reconnect_max_s == 2.5);
  REQUIRE(ApplyOverride(&c, "log.level=debug").ok());
  CHECK(c.log_level == "debug");
  REQUIRE(ApplyOverride(&c, " log.level = notice ").ok());  // spaces around key and value
  CHECK(c.log_level == "notice");
  REQUIRE(ApplyOverride(&c, "camera.uri=").ok());
  CHECK(c.camera_uri.empty());
}

TEST_CASE("Overrides address targets by index or name, and may add one", "[config]") {
  DaemonConfig c;
  REQUIRE(ApplyOverride(&c, "target.0.port=9001").ok());
  CHECK(c.targets[0].port == 9001);
  REQUIRE(ApplyOverride(&c, "target.default.host=10.0.0.7").ok());
  CHECK(c.targets[0].host == "10.0.0.7");
  REQUIRE(ApplyOverride(&c, "target.0.joints=head, l_hand,r_hand").ok());
  CHECK(c.targets[0].joints == std::vector<Joint>{Joint::kHead, Joint::kLeftHand, Joint::kRightHand});
  REQUIRE(ApplyOverride(&c, "target.0.joints=").ok());
  CHECK(c.targets[0].joints.empty());
  // Index == count appends a target with the defaults.
  REQUIRE(ApplyOverride(&c, "target.1.profile=osceleton").ok());
  REQUIRE(c.targets.size() == 2);
  CHECK(c.targets[1].name == "target-1");
  CHECK(c.targets[1].profile == "osceleton");
  CHECK(c.targets[1].port == 9000);
  REQUIRE(ApplyOverride(&c, "target.target-1.port=7110").ok());
  CHECK(c.targets[1].port == 7110);
}

TEST_CASE("A bad override is refused with its reason and changes nothing", "[config]") {
  DaemonConfig c;
  const DaemonConfig before = c;
  const auto refused = [&](const char* assignment, const std::string& fragment) {
    const Status s = ApplyOverride(&c, assignment);
    INFO(assignment << " -> " << s.message());
    CHECK(s.code() == StatusCode::kInvalidArgument);
    CHECK(s.message().find(std::string("override '") + assignment + "': ") == 0);
    CHECK(s.message().find(fragment) != std::string::npos);
  };
  refused("matching.window", "expected section.key=value");
  refused("window=3", "expected section.key=value");
  refused("matching.window=0", "matching.window must be between 1 and 64, not 0");
  refused("matching.window=eight", "matching.window must be an integer, not 'eight'");
  refused("matching.window=8x", "must be an integer");
  refused("camera.realtime=yes", "must be a boolean (true or false), not 'yes'");
  refused("output.heartbeat_hz=fast", "must be a number");
  refused("camera.prot=1", "unknown key 'prot' in [camera]");
  refused("camra.uri=x", "unknown section 'camra' (did you mean 'camera'?)");
  refused("target.0.prot=1", "unknown key 'prot' in [[target]] (did you mean 'port'?)");
  refused("target.0.port=70000", "target.0.port must be between 1 and 65535, not 70000");
  refused("target.2.port=1", "there is no target 2");
  refused("target.studio.port=1", "there is no target named 'studio'");
  refused("target.0=1", "target.INDEX.key");
  refused("target.0.joints=head,nose", "unknown joints: 'nose'");
  refused("target.0.joints=head,,r_hand", "unknown joints: ''");
  refused("target.0.units=km", "must be mm, m or normalised");
  refused("camera.reconnect_min_s=100", "must not be less than camera.reconnect_min_s (100)");
  refused("target.1.name=default", "names must be unique");
  refused("database.path=motions.db", "must be an absolute path");
  CHECK(c.window == before.window);
  CHECK(c.camera_realtime == before.camera_realtime);
  CHECK(c.reconnect_min_s == before.reconnect_min_s);
  CHECK(c.targets.size() == before.targets.size());
  CHECK(c.targets[0].port == before.targets[0].port);
  CHECK(c.targets[0].joints.empty());
}

TEST_CASE("An override whose value is not UTF-8 is refused, as a file's would be", "[config]") {
  // The printed config must parse again; a raw 0xFF in a string would not.
  DaemonConfig c;
  const DaemonConfig before = c;
  for (const char* assignment :
       {"camera.uri=\xff", "target.0.host=h\xc3", "log.level=\xed\xa0\x80", "target.0.name=\xc0\xaf"}) {
    const Status s = ApplyOverride(&c, assignment);
    INFO(s.message());
    CHECK(s.code() == StatusCode::kInvalidArgument);
    CHECK(s.message().find("not valid UTF-8") != std::string::npos);
  }
  CHECK(c == before);
  // Valid UTF-8 still passes, and prints to TOML that parses back equal.
  REQUIRE(ApplyOverride(&c, "camera.uri=/data/caf\xc3\xa9.oni").ok());
  const Result<DaemonConfig> again = ParseDaemonConfig(DaemonConfigToToml(c), "printed.toml", nullptr);
  REQUIRE(again.ok());
  CHECK(*again == c);
}
