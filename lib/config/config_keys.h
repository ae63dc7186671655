// The configuration's keys, once: their names, types, ranges and where each value
// goes. The TOML parser (parse.cc) and the command-line overrides (override.cc) both
// apply values through these tables, so a key is validated the same way in both.
//
// Internal to lib/config. Thread-safety: the tables are immutable after first use.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lib/config/daemon_config.h"

namespace depthcap::config_internal {

enum class ValueKind { kBoolean, kInteger, kNumber, kString, kStringList };

// "a boolean", "an integer", "a number", "a string", "an array of strings".
const char* ValueKindName(ValueKind kind);

// A typed value from the file or an override. For kNumber, an integer given in the
// file arrives as `number` too.
struct Value {
  ValueKind kind = ValueKind::kString;
  bool boolean = false;
  int64_t integer = 0;
  double number = 0;
  std::string string;
  std::vector<std::string> list;
};

// apply: sets a value of the key's kind in S; returns "" when accepted, otherwise the
// problem as words that follow the key's path ("must be between 1 and 65535, not 0").
// format: the key's current value in S as a TOML value ("9000", "\"m\"").
template <typename S>
struct KeySpec {
  std::string_view name;
  ValueKind kind;
  std::function<std::string(const Value&, S*)> apply;
  std::function<std::string(const S&)> format;
};

// A TOML basic string: quoted, with \" \\ and control characters escaped.
std::string TomlString(std::string_view s);

struct SectionSpec {
  std::string_view name;  // the TOML table: "camera"
  std::vector<KeySpec<DaemonConfig>> keys;
};

// [camera], [database], [matching], [output], [log].
const std::vector<SectionSpec>& DaemonSections();
// The keys of one [[target]] table.
const std::vector<KeySpec<TargetConfig>>& TargetKeys();
inline constexpr std::string_view kTargetArray = "target";
inline constexpr size_t kMaxTargets = 16;

// Names of the sections (and "target"), for suggestions.
std::vector<std::string_view> TopLevelNames();
template <typename S>
std::vector<std::string_view> KeyNames(const std::vector<KeySpec<S>>& keys) {
  std::vector<std::string_view> names;
  for (const auto& k : keys) names.push_back(k.name);
  return names;
}

// The default name of the target at `index`: "target-<index>".
std::string DefaultTargetName(size_t index);

// A problem between keys or targets, blamed on one key: target_index is the target
// (or -1 for a section key), key the key's name ("reconnect_max_s", "name").
struct CrossProblem {
  std::string section;  // "camera", or "target"
  int target_index = -1;
  std::string key;
  std::string message;  // the whole message, path included
};
std::vector<CrossProblem> CrossCheck(const DaemonConfig& config);

}  // namespace depthcap::config_internal
