// The daemon's configuration (depthcapd): read from a TOML file, with command-line
// overrides, every problem reported with its file and line.
//
// Keys (docs/service.md, and systemd/depthcap.toml, the commented example):
//   [camera]    uri, realtime, repeat, timeout_ms, reconnect_min_s, reconnect_max_s,
//               learn_room_frames
//   [database]  path, runtime_dir
//   [matching]  window, shortlist, max_cost, features, right_handed, max_users
//   [output]    heartbeat_hz
//   [[target]]  name, profile, host, port, multicast_ttl, multicast_interface, units,
//               mirror, joints, heartbeat, max_datagram, bundles
//                                       (one table per receiver; none = one default)
//   [log]       level
// A missing key keeps the default written below. Paths (database.path,
// database.runtime_dir, an .oni camera.uri) must be absolute: the service runs in /.
//
// Errors: InvalidArgument when the text has any problem (syntax, unknown keys or
// tables, wrong types, out-of-range or unknown values, over-long strings, bad joint
// names, duplicate target names); its message holds every diagnostic, one
// "file:line: message" per line. A text beyond the limits of text_limits.h (64 KiB,
// 8192-byte lines, 64-byte keys, 8 levels of nesting, 2048 entries, UTF-8 with
// ASCII outside strings and comments) is refused with one diagnostic before it is
// parsed. Nothing is half-applied: on error no configuration is returned.
//
// Thread-safety: pure functions over values.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/core/status.h"

namespace depthcap {

// One OSC receiver ([[target]]).
struct TargetConfig {
  std::string name;                  // unique; letters, digits, '-', '_'; default "target-N"
  std::string profile = "depthcap";  // depthcap | osceleton | touchdesigner
  std::string host = "127.0.0.1";    // IPv4 address or host name (no port, no IPv6); multicast allowed
  uint16_t port = 9000;              // UDP, 1..65535
  int multicast_ttl = 1;             // 0..255, for multicast hosts only
  std::string multicast_interface;   // "" = the system's choice; else the IPv4 address of the interface
                                     // to send from (multicast hosts only)
  std::string units;                 // mm | m | normalised (OSCeleton's 0..1 mapping);
                                     // "" = the profile's: normalised for osceleton, else m
  bool mirror = false;               // negate X: the camera's view instead of the mirror view
  std::vector<Joint> joints;         // sent joints, in the order given; empty = all 15
  bool heartbeat = true;             // send this target the status heartbeat
  int max_datagram = 1400;           // bytes, 576..9000: every datagram is shorter
  bool bundles = true;               // false: every OSC message in a datagram of its own

  bool operator==(const TargetConfig&) const = default;
};

struct DaemonConfig {
  // [camera]
  std::string camera_uri;        // "" = first OpenNI2 device; an .oni path; depthcap-virtual://...
  bool camera_realtime = true;   // .oni: at recorded speed (true) or as fast as matched
  bool camera_repeat = false;    // .oni: loop at the end
  int camera_timeout_ms = 2000;  // no frame for this long = camera lost; 100..60000
  double reconnect_min_s = 0.5;  // reconnect back-off: first wait, 0.01..3600 s
  double reconnect_max_s = 30;   // ... doubling up to this, reconnect_min_s..3600 s
  // Frames of the empty room learned at start and removed from every frame after
  // (lib/segment/background.h), 0..900; 0 = none learned
  int learn_room_frames = 0;
  // [database]
  std::string database_path = "/var/lib/depthcap/motions.db";
  std::string runtime_dir = "/run/depthcapd";  // database.identity is written here
  // [matching]
  int window = 8;                 // live frames matched together, 1..64
  int shortlist = 16;             // candidate motions per frame, 0..4096 (0 = every motion)
  double max_cost = 0;            // no-match threshold per window frame, >= 0 (0 = none)
  std::string features = "body";  // paper | both_signs | shape | skeleton | body
  bool right_handed = true;       // a single hand held in front of the body is the right one
  int max_users = 4;              // people followed at once, 1..6 (lib/track's kMaxTrackedUsers)
  // [output]
  double heartbeat_hz = 1.0;  // status message rate, 0..10 (0 = off)
  std::vector<TargetConfig> targets = {DefaultTarget()};
  // [log]
  std::string log_level = "info";  // error | warning | notice | info | debug

  // The one target used when the file has no [[target]]: depthcap@127.0.0.1:9000.
  static TargetConfig DefaultTarget();

  // Field by field (a reload can tell what changed).
  bool operator==(const DaemonConfig&) const = default;
};

// One problem, where it was found. line and column are 1-based; 0 = not known (a
// problem of the file as a whole, or of a command-line override).
struct ConfigDiagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;
};

// "depthcap.toml:12: unknown key 'prot' in [[target]] (did you mean 'port'?)"; without
// a line, "depthcap.toml: message".
std::string FormatDiagnostic(const ConfigDiagnostic& d);

// Parses TOML text; `file_name` is used in the diagnostics only. Every problem found
// is appended to *diagnostics (when not null) and to the Status message.
Result<DaemonConfig> ParseDaemonConfig(std::string_view text, const std::string& file_name,
                                       std::vector<ConfigDiagnostic>* diagnostics);

// Reads (at most 64 KiB and one byte) and parses `path`. NotFound (naming the file)
// when it does not exist, IOError when it cannot be read, else as ParseDaemonConfig.
Result<DaemonConfig> LoadDaemonConfig(const std::string& path, std::vector<ConfigDiagnostic>* diagnostics);

// A command-line override "KEY=VALUE", KEY being "section.key" as in the file:
//   camera.uri=depthcap-virtual://synthetic?motion=wave   matching.window=12
//   log.level=debug   camera.realtime=false   output.heartbeat_hz=0
// or for a target "target.INDEX.key" / "target.NAME.key":
//   target.0.port=9001   target.studio.host=10.0.0.7   target.0.joints=head,l_hand
// INDEX counts from 0 in file order; INDEX == the number of targets appends a new
// target with the defaults (named "target-INDEX"). VALUE is plain text: strings are
// taken as they are (no quotes), booleans are true/false, joint lists are
// comma-separated (empty = all). Validated as the file is; on error (InvalidArgument,
// naming the override) *config is unchanged.
Status ApplyOverride(DaemonConfig* config, std::string_view assignment);

// The form alone of an override: "section.key=value" (any section, key and value):
// InvalidArgument "override '...': expected section.key=value" otherwise. For the
// command line, where a malformed --set is a usage error.
Status CheckOverrideSyntax(std::string_view assignment);

// One value for `key` ("camera.uri", "database.path"), taken as it is (not trimmed),
// validated as the file's key and as ApplyOverride does: for the command-line
// shortcuts. InvalidArgument naming the key ("database.path must be an absolute
// path ..."); on error *config is unchanged.
Status ApplyKeyValue(DaemonConfig* config, std::string_view key, std::string_view value);

// `config` as TOML with every key (for `depthcapd --print-config` and logs); parses
// back to an equal DaemonConfig.
std::string DaemonConfigToToml(const DaemonConfig& config);

// systemd/depthcap.toml, the commented example with every key at its default
// (embedded at build time).
std::string ExampleConfigText();

}  // namespace depthcap
