#include "lib/config/config_keys.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "lib/config/did_you_mean.h"

namespace depthcap::config_internal {
namespace {

std::string FormatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

// The shortest decimal text that reads back as exactly `v`, as a TOML float.
std::string TomlNumber(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";  // not an integer
  return text;
}

std::string OneOf(const std::vector<std::string_view>& allowed) {
  std::string text;
  for (size_t i = 0; i < allowed.size(); ++i) {
    if (i > 0) text += i + 1 == allowed.size() ? " or " : ", ";
    text += allowed[i];
  }
  return text;
}

// A value as quoted in a message: at most 64 bytes of it.
std::string Shown(const std::string& value) {
  constexpr size_t kShown = 64;
  if (value.size() <= kShown) return "'" + value + "'";
  return "'" + value.substr(0, kShown) + "...' (" + std::to_string(value.size()) + " bytes)";
}

std::string Suggestion(std::string_view word, const std::vector<std::string_view>& names) {
  const std::string_view close = ClosestName(word, names);
  return close.empty() ? "" : " (did you mean '" + std::string(close) + "'?)";
}

template <typename S>
KeySpec<S> BoolKey(std::string_view name, bool S::*member) {
  return {name, ValueKind::kBoolean,
          [member](const Value& v, S* s) {
            s->*member = v.boolean;
            return std::string();
          },
          [member](const S& s) { return std::string(s.*member ? "true" : "false"); }};
}

template <typename S, typename M>
KeySpec<S> IntKey(std::string_view name, M S::*member, int64_t lo, int64_t hi) {
  return {name, ValueKind::kInteger,
          [member, lo, hi](const Value& v, S* s) {
            if (v.integer < lo || v.integer > hi) {
              return "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " +
                     std::to_string(v.integer);
            }
            s->*member = static_cast<M>(v.integer);
            return std::string();
          },
          [member](const S& s) { return std::to_string(s.*member); }};
}

template <typename S>
KeySpec<S> NumberKey(std::string_view name, double S::*member, double lo, double hi) {
  return {name, ValueKind::kNumber,
          [member, lo, hi](const Value& v, S* s) {
            if (!std::isfinite(v.number) || v.number < lo || v.number > hi) {
              return "must be between " + FormatNumber(lo) + " and " + FormatNumber(hi) + ", not " +
                     FormatNumber(v.number);
            }
            s->*member = v.number;
            return std::string();
          },
          [member](const S& s) { return TomlNumber(s.*member); }};
}

template <typename S>
KeySpec<S> EnumKey(std::string_view name, std::string S::*member, std::vector<std::string_view> allowed) {
  return {name, ValueKind::kString,
          [member, allowed](const Value& v, S* s) {
            for (std::string_view a : allowed) {
              if (a == v.string) {
                s->*member = v.string;
                return std::string();
              }
            }
            return "must be " + OneOf(allowed) + ", not " + Shown(v.string) + Suggestion(v.string, allowed);
          },
          [member](const S& s) { return TomlString(s.*member); }};
}

// The longest string a key takes unless it says otherwise, in bytes.
constexpr size_t kMaxStringBytes = 256;
// A path: PATH_MAX (4096) less its terminating NUL.
constexpr size_t kMaxPathBytes = 4095;
// An OpenNI2 URI: ONI_MAX_STR (256) less its terminating NUL.
constexpr size_t kMaxUriBytes = 255;

// A string of at most `max_bytes` bytes, checked by `check` (returns the problem or "").
template <typename S>
KeySpec<S> StringKey(std::string_view name, std::string S::*member,
                     std::function<std::string(const std::string&)> check, size_t max_bytes = kMaxStringBytes) {
  return {name, ValueKind::kString,
          [member, check, max_bytes](const Value& v, S* s) {
            if (v.string.size() > max_bytes) {
              return "must be at most " + std::to_string(max_bytes) + " bytes long, not " +
                     std::to_string(v.string.size());
            }
            std::string problem = check ? check(v.string) : std::string();
            if (problem.empty()) s->*member = v.string;
            return problem;
          },
          [member](const S& s) { return TomlString(s.*member); }};
}

std::string AbsolutePath(const std::string& path) {
  if (path.empty()) return "must not be empty";
  if (path[0] != '/') {
    return "must be an absolute path (the service runs in /), not '" + path + "'";
  }
  return "";
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string CameraUri(const std::string& uri) {
  if (EndsWith(uri, ".oni") && uri.find("://") == std::string::npos && uri[0] != '/') {
    return "must name an .oni file by its absolute path (the service runs in /), not '" + uri + "'";
  }
  return "";
}

bool AllDigits(std::string_view s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos; }

// Dotted decimal as inet_pton reads it: four numbers 0..255, no leading zeros.
bool IsIpv4Address(std::string_view text, uint32_t* address = nullptr) {
  uint32_t value = 0;
  for (int part = 0; part < 4; ++part) {
    const size_t dot = part < 3 ? text.find('.') : text.size();
    if (dot == std::string_view::npos) return false;
    const std::string_view number = text.substr(0, dot);
    unsigned n = 0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), n);
    if (!AllDigits(number) || number.size() > 3 || (number.size() > 1 && number[0] == '0')) return false;
    if (ec != std::errc() || n > 255) return false;
    value = (value << 8) | n;
    text.remove_prefix(std::min(text.size(), dot + 1));
    if (part < 3 && text.empty()) return false;
  }
  if (address != nullptr) *address = value;
  return true;
}

// What UdpSender::Open (platform/net) refuses without a look-up: a port written into
// the host, an IPv6 address, a dotted number that is no IPv4 address, other characters.
std::string HostName(const std::string& host) {
  if (host.empty()) return "must not be empty";
  if (const size_t colon = host.find(':'); colon != std::string::npos) {
    const std::string port = host.substr(colon + 1);
    if (colon > 0 && host.find(':', colon + 1) == std::string::npos && AllDigits(port)) {
      return Shown(host) + " holds a port: give the host alone and the port as port = " + port;
    }
    return Shown(host) + " is an IPv6 address (or holds a ':'): only IPv4 addresses and host names are supported";
  }
  for (char c : host) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    if (!ok) return "must be an IPv4 address or a host name, not " + Shown(host);
  }
  if (host.find_first_not_of("0123456789.") == std::string::npos && !IsIpv4Address(host)) {
    return Shown(host) + " is not an IPv4 address: four numbers 0..255 with dots between (e.g. 192.168.1.20)";
  }
  return "";
}

std::string InterfaceAddress(const std::string& address) {
  if (address.empty() || IsIpv4Address(address)) return "";
  return "must be the IPv4 address of the interface to send from (e.g. 192.168.1.20), not " + Shown(address) +
         ": interface names are not taken";
}

std::string TargetName(const std::string& name) {
  if (name.empty()) return "must not be empty";
  const char first = name[0];
  if (!((first >= 'a' && first <= 'z') || (first >= 'A' && first <= 'Z'))) {
    return "must start with a letter, not '" + name + "'";
  }
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!ok) return "may hold only letters, digits, '-' and '_', not '" + name + "'";
  }
  return "";
}

std::vector<std::string_view> AllJointNames() {
  std::vector<std::string_view> names;
  for (size_t i = 0; i < kJointCount; ++i) names.push_back(JointName(static_cast<Joint>(i)));
  return names;
}

KeySpec<TargetConfig> JointsKey() {
  return {"joints", ValueKind::kStringList,
          [](const Value& v, TargetConfig* t) {
            std::vector<Joint> joints;
            std::string unknown;  // every unknown name, with its likely joint
            std::string twice;
            const std::vector<std::string_view> all = AllJointNames();
            for (const std::string& name : v.list) {
              Joint joint;
              if (!JointFromName(name, &joint)) {
                unknown += (unknown.empty() ? "" : ", ") + Shown(name) + Suggestion(name, all);
                continue;
              }
              if (std::find(joints.begin(), joints.end(), joint) != joints.end()) {
                if (twice.empty()) twice = "names " + Shown(name) + " twice";
                continue;
              }
              joints.push_back(joint);
            }
            if (!unknown.empty()) {
              std::string names;
              for (std::string_view n : all) names += (names.empty() ? "" : " ") + std::string(n);
              return "names unknown joints: " + unknown + "; the joints are " + names;
            }
            if (!twice.empty()) return twice;
            t->joints = std::move(joints);
            return std::string();
          },
          [](const TargetConfig& t) {
            std::string text = "[";
            for (size_t i = 0; i < t.joints.size(); ++i) {
              text += (i > 0 ? ", " : "") + TomlString(JointName(t.joints[i]));
            }
            return text + "]";
          }};
}

// units: one of the names, or "" for the profile's own (normalised for osceleton).
KeySpec<TargetConfig> UnitsKey() {
  KeySpec<TargetConfig> named = EnumKey<TargetConfig>("units", &TargetConfig::units, {"mm", "m", "normalised"});
  auto apply = named.apply;
  named.apply = [apply](const Value& v, TargetConfig* t) {
    if (!v.string.empty()) return apply(v, t);
    t->units.clear();
    return std::string();
  };
  return named;
}

std::vector<SectionSpec> MakeSections() {
  using C = DaemonConfig;
  return {
      {"camera",
       {StringKey<C>("uri", &C::camera_uri, CameraUri, kMaxUriBytes), BoolKey<C>("realtime", &C::camera_realtime),
        BoolKey<C>("repeat", &C::camera_repeat), IntKey<C>("timeout_ms", &C::camera_timeout_ms, 100, 60000),
        NumberKey<C>("reconnect_min_s", &C::reconnect_min_s, 0.01, 3600),
        NumberKey<C>("reconnect_max_s", &C::reconnect_max_s, 0.01, 3600),
        IntKey<C>("learn_room_frames", &C::learn_room_frames, 0, 900)}},
      {"database",
       {StringKey<C>("path", &C::database_path, AbsolutePath, kMaxPathBytes),
        StringKey<C>("runtime_dir", &C::runtime_dir, AbsolutePath, kMaxPathBytes)}},
      {"matching",
       {IntKey<C>("window", &C::window, 1, 64), IntKey<C>("shortlist", &C::shortlist, 0, 4096),
        NumberKey<C>("max_cost", &C::max_cost, 0, 1e18),
        EnumKey<C>("features", &C::features, {"paper", "both_signs", "shape", "skeleton", "body"}),
        BoolKey<C>("right_handed", &C::right_handed), IntKey<C>("max_users", &C::max_users, 1, 6)}},
      {"output", {NumberKey<C>("heartbeat_hz", &C::heartbeat_hz, 0, 10)}},
      {"log", {EnumKey<C>("level", &C::log_level, {"error", "warning", "notice", "info", "debug"})}},
  };
}

std::vector<KeySpec<TargetConfig>> MakeTargetKeys() {
  using T = TargetConfig;
  return {
      StringKey<T>("name", &T::name, TargetName, 64),
      EnumKey<T>("profile", &T::profile, {"depthcap", "osceleton", "touchdesigner"}),
      StringKey<T>("host", &T::host, HostName, 253),
      IntKey<T>("port", &T::port, 1, 65535),
      IntKey<T>("multicast_ttl", &T::multicast_ttl, 0, 255),
      StringKey<T>("multicast_interface", &T::multicast_interface, InterfaceAddress, 64),
      UnitsKey(),
      BoolKey<T>("mirror", &T::mirror),
      JointsKey(),
      BoolKey<T>("heartbeat", &T::heartbeat),
      IntKey<T>("max_datagram", &T::max_datagram, 576, 9000),
      BoolKey<T>("bundles", &T::bundles),
  };
}

}  // namespace

const char* ValueKindName(ValueKind kind) {
  switch (kind) {
    case ValueKind::kBoolean: return "a boolean (true or false)";
    case ValueKind::kInteger: return "an integer";
    case ValueKind::kNumber: return "a number";
    case ValueKind::kString: return "a string";
    case ValueKind::kStringList: return "an array of strings";
  }
  return "?";
}

const std::vector<SectionSpec>& DaemonSections() {
  static const std::vector<SectionSpec> sections = MakeSections();
  return sections;
}

const std::vector<KeySpec<TargetConfig>>& TargetKeys() {
  static const std::vector<KeySpec<TargetConfig>> keys = MakeTargetKeys();
  return keys;
}

std::vector<std::string_view> TopLevelNames() {
  std::vector<std::string_view> names;
  for (const SectionSpec& s : DaemonSections()) names.push_back(s.name);
  names.push_back(kTargetArray);
  return names;
}

std::string TomlString(std::string_view s) {
  std::string text = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      text += '\\';
      text += c;
    } else if (u < 0x20 || u == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\u%04x", u);
      text += escape;
    } else {
      text += c;
    }
  }
  return text + "\"";
}

std::string DefaultTargetName(size_t index) { return "target-" + std::to_string(index); }

std::vector<CrossProblem> CrossCheck(const DaemonConfig& config) {
  std::vector<CrossProblem> problems;
  if (config.reconnect_max_s < config.reconnect_min_s) {
    problems.push_back({"camera", -1, "reconnect_max_s",
                        "camera.reconnect_max_s (" + FormatNumber(config.reconnect_max_s) +
                            ") must not be less than camera.reconnect_min_s (" + FormatNumber(config.reconnect_min_s) +
                            ")"});
  }
  if (config.targets.empty()) {
    problems.push_back({"target", -1, "", "at least one [[target]] is needed"});
  }
  if (config.targets.size() > kMaxTargets) {
    problems.push_back(
        {"target", static_cast<int>(kMaxTargets), "",
         "at most " + std::to_string(kMaxTargets) + " targets, not " + std::to_string(config.targets.size())});
  }
  for (size_t i = 0; i < config.targets.size(); ++i) {
    const TargetConfig& t = config.targets[i];
    uint32_t address = 0;
    const bool ipv4 = IsIpv4Address(t.host, &address);
    const bool group = ipv4 && (address >> 28) == 0xE;  // 224.0.0.0/4
    if (!t.multicast_interface.empty() && ipv4 && !group) {
      problems.push_back({"target", static_cast<int>(i), "multicast_interface",
                          "target." + std::to_string(i) + ".multicast_interface is for a multicast group only: " +
                              "host '" + t.host + "' is not one (224.0.0.0 to 239.255.255.255)"});
    }
  }
  std::set<std::string> names;
  for (size_t i = 0; i < config.targets.size(); ++i) {
    const std::string& name = config.targets[i].name;
    if (!names.insert(name).second) {
      problems.push_back(
          {"target", static_cast<int>(i), "name",
           "target." + std::to_string(i) + ".name '" + name + "' is used by an earlier target: names must be unique"});
    }
  }
  return problems;
}

}  // namespace depthcap::config_internal

namespace depthcap {

TargetConfig DaemonConfig::DefaultTarget() {
  TargetConfig t;
  t.name = "default";
  return t;
}

std::string FormatDiagnostic(const ConfigDiagnostic& d) {
  if (d.line <= 0) return d.file + ": " + d.message;
  return d.file + ":" + std::to_string(d.line) + ": " + d.message;
}

}  // namespace depthcap
