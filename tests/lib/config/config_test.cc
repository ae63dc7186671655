#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <future>
#include <sstream>
#include <string>

#include "lib/config/daemon_config.h"
#include "lib/config/did_you_mean.h"

using namespace depthcap;

namespace {

// Parses `text` as "t.toml"; the diagnostics as "line: message" lines.
struct Parsed {
  Result<DaemonConfig> config = Status::InvalidArgument("not parsed");
  std::vector<ConfigDiagnostic> diagnostics;
};
Parsed Parse(const std::string& text) {
  Parsed p;
  p.config = ParseDaemonConfig(text, "t.toml", &p.diagnostics);
  return p;
}

bool HasDiagnostic(const Parsed& p, int line, const std::string& fragment) {
  for (const ConfigDiagnostic& d : p.diagnostics) {
    if (d.line == line && d.message.find(fragment) != std::string::npos) return true;
  }
  return false;
}

std::string Dump(const Parsed& p) {
  std::string s;
  for (const auto& d : p.diagnostics) s += FormatDiagnostic(d) + "\n";
  return s;
}

}  // namespace

TEST_CASE("An empty file gives the documented defaults", "[config]") {
  const Parsed p = Parse("");
  REQUIRE(p.config.ok());
  CHECK(p.diagnostics.empty());
  const DaemonConfig& c = *p.config;
  CHECK(c.camera_uri.empty());
  CHECK(c.camera_realtime);
  CHECK_FALSE(c.camera_repeat);
  CHECK(c.camera_timeout_ms == 2000);
  CHECK(c.reconnect_min_s == 0.5);
  CHECK(c.reconnect_max_s == 30.0);
  CHECK(c.learn_room_frames == 0);
  CHECK(c.database_path == "/var/lib/depthcap/motions.db");
  CHECK(c.runtime_dir == "/run/depthcapd");
  CHECK(c.window == 8);
  CHECK(c.shortlist == 16);
  CHECK(c.max_cost == 0.0);
  CHECK(c.features == "body");
  CHECK(c.right_handed);
  CHECK(c.max_users == 4);
  CHECK(c.heartbeat_hz == 1.0);
  CHECK(c.log_level == "info");
  REQUIRE(c.targets.size() == 1);
  const TargetConfig& t = c.targets[0];
  CHECK(t.name == "default");
  CHECK(t.profile == "depthcap");
  CHECK(t.host == "127.0.0.1");
  CHECK(t.port == 9000);
  CHECK(t.multicast_ttl == 1);
  CHECK(t.multicast_interface.empty());
  CHECK(t.units.empty());  // the profile's own
  CHECK_FALSE(t.mirror);
  CHECK(t.joints.empty());
}

TEST_CASE("Every key is parsed into its field", "[config]") {
  const Parsed p = Parse(R"(
[camera]
uri = "/var/lib/depthcap/show.oni"
realtime = false
repeat = true
timeout_ms = 500
reconnect_min_s = 1
reconnect_max_s = 60.5
learn_room_frames = 45

[database]
path = "/srv/motions.db"
runtime_dir = "/run/other"

[matching]
window = 12
shortlist = 0
max_cost = 1500.5
features = "skeleton"
right_handed = false

[output]
heartbeat_hz = 2.5

[log]
level = "debug"

[[target]]
name = "td"
profile = "touchdesigner"
host = "239.0.0.1"
port = 7000
multicast_ttl = 4
multicast_interface = "192.168.1.20"
units = "mm"
mirror = true
joints = ["head", "l_hand", "r_hand"]

[[target]]
profile = "osceleton"
port = 7110
units = "normalised"
)");
  INFO(Dump(p));
  REQUIRE(p.config.ok());
  const DaemonConfig& c = *p.config;
  CHECK(c.camera_uri == "/var/lib/depthcap/show.oni");
  CHECK_FALSE(c.camera_realtime);
  CHECK(c.camera_repeat);
  CHECK(c.camera_timeout_ms == 500);
  CHECK(c.reconnect_min_s == 1.0);
  CHECK(c.reconnect_max_s == 60.5);
  CHECK(c.learn_room_frames == 45);
  CHECK(c.database_path == "/srv/motions.db");
  CHECK(c.runtime_dir == "/run/other");
  CHECK(c.window == 12);
  CHECK(c.shortlist == 0);
  CHECK(c.max_cost == 1500.5);
  CHECK(c.features == "skeleton");
  CHECK_FALSE(c.right_handed);
  CHECK(c.heartbeat_hz == 2.5);
  CHECK(c.log_level == "debug");
  REQUIRE(c.targets.size() == 2);
  const TargetConfig& td = c.targets[0];
  CHECK(td.name == "td");
  CHECK(td.profile == "touchdesigner");
  CHECK(td.host == "239.0.0.1");
  CHECK(td.port == 7000);
  CHECK(td.multicast_ttl == 4);
  CHECK(td.multicast_interface == "192.168.1.20");
  CHECK(td.units == "mm");
  CHECK(td.mirror);
  CHECK(td.joints == std::vector<Joint>{Joint::kHead, Joint::kLeftHand, Joint::kRightHand});
  const TargetConfig& osc = c.targets[1];
  CHECK(osc.name == "target-1");  // no name given: by its index
  CHECK(osc.profile == "osceleton");
  CHECK(osc.port == 7110);
  CHECK(osc.units == "normalised");
  CHECK(osc.host == "127.0.0.1");
}

TEST_CASE("An unknown key is named with its line and the likely key", "[config]") {
  const Parsed p = Parse("[[target]]\nname = \"a\"\nprot = 9001\n");
  REQUIRE_FALSE(p.config.ok());
  REQUIRE(p.diagnostics.size() == 1);
  CHECK(FormatDiagnostic(p.diagnostics[0]) == "t.toml:3: unknown key 'prot' in [[target]] (did you mean 'port'?)");
  CHECK(p.diagnostics[0].column == 1);
  CHECK(p.config.status().code() == StatusCode::kInvalidArgument);
  CHECK(p.config.status().message() == FormatDiagnostic(p.diagnostics[0]));

  const Parsed section = Parse("[camera]\n\nuir = \"x\"\n");
  CHECK(HasDiagnostic(section, 3, "unknown key 'uir' in [camera] (did you mean 'uri'?)"));
  const Parsed table = Parse("[outptu]\nheartbeat_hz = 1\n");
  CHECK(HasDiagnostic(table, 1, "unknown table [outptu] (did you mean [output]?)"));
  const Parsed misplaced = Parse("[output]\nport = 9001\n");
  CHECK(HasDiagnostic(misplaced, 2, "unknown key 'port' in [output] (it belongs in [[target]])"));
  const Parsed nothing_close = Parse("[log]\nzzzzzz = 1\n");
  REQUIRE(nothing_close.diagnostics.size() == 1);
  CHECK(nothing_close.diagnostics[0].message == "unknown key 'zzzzzz' in [log]");
  const Parsed single = Parse("[target]\nport = 1\n");
  CHECK(HasDiagnostic(single, 1, "[target] must be written [[target]]"));
}

TEST_CASE("A value of the wrong type is named with its line", "[config]") {
  const Parsed p = Parse(
      "[camera]\ntimeout_ms = \"2000\"\nrealtime = 1\n[[target]]\nport = 9000.0\n"
      "joints = [\"head\", 3]\n");
  INFO(Dump(p));
  REQUIRE_FALSE(p.config.ok());
  CHECK(p.diagnostics.size() == 4);
  CHECK(HasDiagnostic(p, 2, "camera.timeout_ms must be an integer, not a string"));
  CHECK(HasDiagnostic(p, 3, "camera.realtime must be a boolean (true or false), not an integer"));
  CHECK(HasDiagnostic(p, 5, "target.0.port must be an integer, not a floating-point number"));
  CHECK(HasDiagnostic(p, 6, "target.0.joints must be an array of strings, but holds an integer"));
  // An integer is a fine number.
  CHECK(Parse("[output]\nheartbeat_hz = 2\n").config.ok());
  CHECK(HasDiagnostic(Parse("camera = 3\n"), 1, "camera must be a table"));
}

TEST_CASE("Values out of their range are refused with the range", "[config]") {
  const Parsed p = Parse(R"([camera]
timeout_ms = 50
reconnect_min_s = 0
[matching]
window = 65
shortlist = -1
max_cost = -1.0
[output]
heartbeat_hz = 10.5
[[target]]
port = 0
multicast_ttl = 256
[[target]]
port = 65536
)");
  INFO(Dump(p));
  CHECK(p.diagnostics.size() == 9);
  CHECK(HasDiagnostic(p, 2, "camera.timeout_ms must be between 100 and 60000, not 50"));
  CHECK(HasDiagnostic(p, 3, "camera.reconnect_min_s must be between 0.01 and 3600, not 0"));
  CHECK(HasDiagnostic(p, 5, "matching.window must be between 1 and 64, not 65"));
  CHECK(HasDiagnostic(p, 6, "matching.shortlist must be between 0 and 4096, not -1"));
  CHECK(HasDiagnostic(p, 7, "matching.max_cost must be between 0 and"));
  CHECK(HasDiagnostic(p, 9, "output.heartbeat_hz must be between 0 and 10, not 10.5"));
  CHECK(HasDiagnostic(p, 11, "target.0.port must be between 1 and 65535, not 0"));
  CHECK(HasDiagnostic(p, 12, "target.0.multicast_ttl must be between 0 and 255, not 256"));
  CHECK(HasDiagnostic(p, 14, "target.1.port must be between 1 and 65535, not 65536"));
  // The ends of each range are accepted.
  const Parsed edges = Parse("[matching]\nwindow = 64\n[output]\nheartbeat_hz = 0\n[[target]]\nport = 65535\n");
  INFO(Dump(edges));
  CHECK(edges.config.ok());
}

TEST_CASE("camera.learn_room_frames: 0..900, refused outside with the key and the range", "[config]") {
  for (int n : {0, 30, 900}) {
    const Parsed p = Parse("[camera]\nlearn_room_frames = " + std::to_string(n) + "\n");
    INFO(Dump(p));
    REQUIRE(p.config.ok());
    CHECK(p.config->learn_room_frames == n);
  }
  CHECK(HasDiagnostic(Parse("[camera]\nlearn_room_frames = 901\n"), 2,
                      "camera.learn_room_frames must be between 0 and 900, not 901"));
  CHECK(HasDiagnostic(Parse("[camera]\nlearn_room_frames = -1\n"), 2,
                      "camera.learn_room_frames must be between 0 and 900, not -1"));
}

TEST_CASE("matching.max_users: 1..6, refused outside with the key and the range", "[config]") {
  for (int n : {1, 3, 6}) {
    const Parsed p = Parse("[matching]\nmax_users = " + std::to_string(n) + "\n");
    INFO(Dump(p));
    REQUIRE(p.config.ok());
    CHECK(p.config->max_users == n);
  }
  CHECK(HasDiagnostic(Parse("[matching]\nmax_users = 0\n"), 2, "matching.max_users must be between 1 and 6, not 0"));
  CHECK(HasDiagnostic(Parse("[matching]\nmax_users = 7\n"), 2, "matching.max_users must be between 1 and 6, not 7"));
  CHECK(HasDiagnostic(Parse("[matching]\nmax_users = \"two\"\n"), 2, "matching.max_users must be an integer"));
  DaemonConfig c;
  CHECK(ApplyOverride(&c, "matching.max_users=2").ok());
  CHECK(c.max_users == 2);
  const Status bad = ApplyOverride(&c, "matching.max_users=9");
  CHECK_FALSE(bad.ok());
  CHECK(bad.message().find("matching.max_users") != std::string::npos);
  CHECK(c.max_users == 2);  // unchanged
  // It goes through --print-config and back.
  c.max_users = 5;
  const Parsed back = Parse(DaemonConfigToToml(c));
  REQUIRE(back.config.ok());
  CHECK(back.config->max_users == 5);
}

TEST_CASE("A target host the sender would refuse is refused with its line", "[config]") {
  const Parsed p = Parse(R"([[target]]
host = "127.0.0.1:9000"
[[target]]
host = "::1"
[[target]]
host = "256.1.1.1"
[[target]]
host = "10.0.0"
[[target]]
host = "studio pc"
[[target]]
host = "239.0.0.1"
multicast_interface = "nosuchif0"
[[target]]
host = "127.0.0.1"
multicast_interface = "192.168.1.20"
)");
  INFO(Dump(p));
  CHECK(p.diagnostics.size() == 7);
  CHECK(HasDiagnostic(p, 2,
                      "target.0.host '127.0.0.1:9000' holds a port: give the host alone and the port as port = 9000"));
  CHECK(HasDiagnostic(p, 4, "target.1.host '::1' is an IPv6 address (or holds a ':'): only IPv4 addresses"));
  CHECK(HasDiagnostic(p, 6, "target.2.host '256.1.1.1' is not an IPv4 address: four numbers 0..255"));
  CHECK(HasDiagnostic(p, 8, "target.3.host '10.0.0' is not an IPv4 address"));
  CHECK(HasDiagnostic(p, 10, "target.4.host must be an IPv4 address or a host name, not 'studio pc'"));
  CHECK(HasDiagnostic(p, 13, "target.5.multicast_interface must be the IPv4 address of the interface to send from"));
  CHECK(HasDiagnostic(p, 16, "target.6.multicast_interface is for a multicast group only: host '127.0.0.1' is not"));
  // What the sender takes: addresses, names, a group with its interface's address.
  CHECK(Parse("[[target]]\nhost = \"studio-pc.local\"\n").config.ok());
  CHECK(Parse("[[target]]\nhost = \"10.0.0.255\"\n").config.ok());
  CHECK(Parse("[[target]]\nhost = \"239.255.0.1\"\nmulticast_interface = \"10.0.0.2\"\n").config.ok());
  DaemonConfig c;
  CHECK(ApplyOverride(&c, "target.0.host=127.0.0.1:7110").message().find("holds a port") != std::string::npos);
  CHECK(ApplyOverride(&c, "target.0.multicast_interface=eth0").message().find("IPv4 address of the interface") !=
        std::string::npos);
}

TEST_CASE("Keys that depend on each other are checked together", "[config]") {
  const Parsed p = Parse("[camera]\nreconnect_min_s = 10\nreconnect_max_s = 5\n");
  CHECK(HasDiagnostic(p, 3, "camera.reconnect_max_s (5) must not be less than camera.reconnect_min_s (10)"));
  const Parsed dup = Parse("[[target]]\nname = \"a\"\n[[target]]\nport = 1\nname = \"a\"\n");
  CHECK(HasDiagnostic(dup, 5, "target.1.name 'a' is used by an earlier target"));
  CHECK(HasDiagnostic(Parse("target = []\n"), 1, "at least one [[target]]"));
}

TEST_CASE("Unknown profiles, units, levels and joints are named with a suggestion", "[config]") {
  const Parsed p = Parse(R"([log]
level = "warn"
[matching]
features = "shapes"
[[target]]
profile = "osceleton2"
units = "normalized"
joints = ["head", "l_hnd", "pelvis"]
[[target]]
joints = ["head", "head"]
name = "9lives"
)");
  INFO(Dump(p));
  CHECK(HasDiagnostic(p, 2,
                      "log.level must be error, warning, notice, info or debug, not 'warn' (did you mean 'warning'?)"));
  CHECK(HasDiagnostic(p, 4, "(did you mean 'shape'?)"));
  CHECK(HasDiagnostic(
      p, 6,
      "target.0.profile must be depthcap, osceleton or touchdesigner, not 'osceleton2' (did you mean 'osceleton'?)"));
  CHECK(
      HasDiagnostic(p, 7, "target.0.units must be mm, m or normalised, not 'normalized' (did you mean 'normalised'?)"));
  CHECK(HasDiagnostic(p, 8,
                      "target.0.joints names unknown joints: 'l_hnd' (did you mean 'l_hand'?), 'pelvis'; the joints "
                      "are head neck torso"));
  CHECK(HasDiagnostic(p, 10, "target.1.joints names 'head' twice"));
  CHECK(HasDiagnostic(p, 11, "target.1.name must start with a letter"));
  CHECK(p.diagnostics.size() == 7);
}

TEST_CASE("Every problem of a file is reported at once, in line order", "[config]") {
  const Parsed p = Parse("[camera]\ntimeout_ms = 1\nbogus = 2\n[[target]]\nprot = 1\nunits = \"km\"\n");
  REQUIRE_FALSE(p.config.ok());
  REQUIRE(p.diagnostics.size() == 4);
  const int lines[] = {2, 3, 5, 6};
  for (size_t i = 0; i < p.diagnostics.size(); ++i) CHECK(p.diagnostics[i].line == lines[i]);
  const std::string message = p.config.status().message();
  CHECK(message.find("t.toml:2: camera.timeout_ms") == 0);
  CHECK(message.find("\nt.toml:3: unknown key 'bogus'") != std::string::npos);
  CHECK(message.find("\nt.toml:5: unknown key 'prot'") != std::string::npos);
  CHECK(message.find("\nt.toml:6: target.0.units") != std::string::npos);
}

TEST_CASE("Relative paths are refused: the service runs in /", "[config]") {
  const Parsed p = Parse("[database]\npath = \"motions.db\"\nruntime_dir = \"\"\n[camera]\nuri = \"show.oni\"\n");
  INFO(Dump(p));
  CHECK(HasDiagnostic(p, 2, "database.path must be an absolute path"));
  CHECK(HasDiagnostic(p, 3, "database.runtime_dir must not be empty"));
  CHECK(HasDiagnostic(p, 5, "camera.uri must name an .oni file by its absolute path"));
  CHECK(Parse("[camera]\nuri = \"depthcap-virtual://synthetic?motion=wave\"\n").config.ok());
}

TEST_CASE("Text that is not TOML gives toml++'s reason with our file and line", "[config]") {
  const Parsed p = Parse("[camera]\nuri = \"a\"\ntimeout_ms = = 3\n");
  REQUIRE_FALSE(p.config.ok());
  REQUIRE(p.diagnostics.size() == 1);
  CHECK(p.diagnostics[0].file == "t.toml");
  CHECK(p.diagnostics[0].line == 3);
  CHECK(p.diagnostics[0].message.find("not valid TOML: ") == 0);
  CHECK(p.config.status().message().find("t.toml:3: not valid TOML") == 0);
  const Parsed unclosed = Parse("[camera\n");
  REQUIRE(unclosed.diagnostics.size() == 1);
  CHECK(unclosed.diagnostics[0].line == 1);
  const Parsed twice = Parse("[log]\nlevel = \"info\"\nlevel = \"debug\"\n");
  REQUIRE(twice.diagnostics.size() == 1);
  CHECK(twice.diagnostics[0].line == 3);
}

TEST_CASE("A missing file is NotFound, naming the file", "[config]") {
  std::vector<ConfigDiagnostic> diagnostics;
  const Result<DaemonConfig> r = LoadDaemonConfig("/nonexistent-depthcap/depthcap.toml", &diagnostics);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().code() == StatusCode::kNotFound);
  CHECK(r.status().message().find("/nonexistent-depthcap/depthcap.toml") != std::string::npos);
}

// A FIFO at the config path: refused at once, naming it, instead of waiting for a
// writer. Bounded: the load runs on a thread; if it blocks past 5 s, a writer opens
// and closes the FIFO (so the old, blocking read ends) and the test fails.
TEST_CASE("A FIFO, a folder or a device is refused without blocking", "[config]") {
  char dir_template[] = "/tmp/depthcap-config-fifo-XXXXXX";
  REQUIRE(::mkdtemp(dir_template) != nullptr);
  const std::string dir = dir_template;
  const std::string fifo = dir + "/live.toml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto load = std::async(std::launch::async, [&] {
    std::vector<ConfigDiagnostic> diagnostics;
    return LoadDaemonConfig(fifo, &diagnostics).status();
  });
  const bool finished = load.wait_for(std::chrono::seconds(5)) == std::future_status::ready;
  if (!finished) {
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // the reader is there
    if (writer >= 0) ::close(writer);
  }
  const Status fifo_status = load.get();
  CHECK(finished);
  CHECK(fifo_status.code() == StatusCode::kIOError);
  CHECK(fifo_status.message() == fifo + ": is not a regular file (a FIFO): a config must be a plain file, read whole");
  std::vector<ConfigDiagnostic> diagnostics;
  const Status folder = LoadDaemonConfig(dir, &diagnostics).status();
  CHECK(folder.message() == dir + ": is a folder, not a file");
  const Status device = LoadDaemonConfig("/dev/null", &diagnostics).status();
  CHECK(device.message().find("/dev/null: is not a regular file (a character device)") != std::string::npos);
  CHECK(diagnostics.empty());
  std::remove(fifo.c_str());
  ::rmdir(dir.c_str());
}

TEST_CASE("A file on disk is loaded and its diagnostics name it", "[config]") {
  const std::string path = "config_test_load.toml";
  {
    std::ofstream out(path);
    out << "[matching]\nwindow = 4\n";
  }
  std::vector<ConfigDiagnostic> none;
  const Result<DaemonConfig> good = LoadDaemonConfig(path, &none);
  REQUIRE(good.ok());
  CHECK(good->window == 4);
  {
    std::ofstream out(path);
    out << "[matching]\nwindow = 0\n";
  }
  std::vector<ConfigDiagnostic> found;
  const Result<DaemonConfig> bad = LoadDaemonConfig(path, &found);
  std::remove(path.c_str());
  REQUIRE_FALSE(bad.ok());
  REQUIRE(found.size() == 1);
  CHECK(found[0].file == path);
  CHECK(FormatDiagnostic(found[0]) == path + ":2: matching.window must be between 1 and 64, not 0");
}

TEST_CASE("The example config parses without diagnostics and holds the defaults", "[config]") {
  const std::string path = std::string(DEPTHCAP_SOURCE_DIR) + "/systemd/depthcap.toml";
  std::vector<ConfigDiagnostic> diagnostics;
  const Result<DaemonConfig> r = LoadDaemonConfig(path, &diagnostics);
  INFO(r.status().message());
  REQUIRE(r.ok());
  CHECK(diagnostics.empty());
  // Every value in the example is the default.
  const DaemonConfig defaults;
  const DaemonConfig& c = *r;
  CHECK(c.camera_uri == defaults.camera_uri);
  CHECK(c.camera_timeout_ms == defaults.camera_timeout_ms);
  CHECK(c.reconnect_max_s == defaults.reconnect_max_s);
  CHECK(c.database_path == defaults.database_path);
  CHECK(c.window == defaults.window);
  CHECK(c.features == defaults.features);
  CHECK(c.right_handed == defaults.right_handed);
  CHECK(c.heartbeat_hz == defaults.heartbeat_hz);
  REQUIRE(c.targets.size() == 1);
  CHECK(c.targets[0].name == defaults.targets[0].name);
  CHECK(c.targets[0].port == defaults.targets[0].port);
  CHECK(c.log_level == defaults.log_level);
  // The embedded copy is the same file.
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(ExampleConfigText() == text.str());
}

TEST_CASE("ClosestName suggests only likely typos", "[config]") {
  const std::vector<std::string_view> names = {"port", "host", "profile", "multicast_ttl"};
  CHECK(ClosestName("prot", names) == "port");
  CHECK(ClosestName("Port", names) == "port");
  CHECK(ClosestName("profil", names) == "profile");
  CHECK(ClosestName("multicast_tl", names) == "multicast_ttl");
  CHECK(ClosestName("xyz", names).empty());
  CHECK(ClosestName("colour", names).empty());
}

TEST_CASE("A configuration written as TOML parses back equal", "[config]") {
  DaemonConfig c;
  CHECK(c == DaemonConfig{});
  const std::string defaults = DaemonConfigToToml(c);
  INFO(defaults);
  const Parsed back = Parse(defaults);
  REQUIRE(back.config.ok());
  CHECK(*back.config == c);
  CHECK(defaults.find("[camera]\nuri = \"\"\nrealtime = true\n") == 0);
  CHECK(defaults.find("reconnect_max_s = 30.0\n") != std::string::npos);
  CHECK(defaults.find("[[target]]\nname = \"default\"\n") != std::string::npos);

  REQUIRE(ApplyOverride(&c, "camera.uri=depthcap-virtual://synthetic?motion=\"wave\"\\1").ok());
  REQUIRE(ApplyOverride(&c, "camera.reconnect_min_s=0.1").ok());
  REQUIRE(ApplyOverride(&c, "matching.max_cost=123456789.125").ok());
  REQUIRE(ApplyOverride(&c, "target.0.joints=r_foot,head").ok());
  REQUIRE(ApplyOverride(&c, "target.1.host=239.1.2.3").ok());
  REQUIRE(ApplyOverride(&c, "target.1.multicast_interface=192.168.1.20").ok());
  REQUIRE(ApplyOverride(&c, "target.1.mirror=true").ok());
  CHECK_FALSE(c == DaemonConfig{});
  const std::string changed = DaemonConfigToToml(c);
  INFO(changed);
  const Parsed again = Parse(changed);
  REQUIRE(again.config.ok());
  CHECK(*again.config == c);
  CHECK(again.config->camera_uri == "depthcap-virtual://synthetic?motion=\"wave\"\\1");
  CHECK(again.config->reconnect_min_s == 0.1);
  REQUIRE(again.config->targets.size() == 2);
  CHECK(again.config->targets[0].joints == std::vector<Joint>{Joint::kRightFoot, Joint::kHead});
}
