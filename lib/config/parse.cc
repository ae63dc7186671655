// TOML text -> DaemonConfig through the key tables of config_keys.h.
#include <algorithm>
#include <map>
#include <optional>

#define TOML_EXCEPTIONS 0
#include <toml++/toml.h>

#include "lib/config/config_keys.h"
#include "lib/config/daemon_config.h"
#include "lib/config/did_you_mean.h"
#include "lib/config/text_limits.h"

namespace depthcap {
namespace {

using config_internal::KeySpec;
using config_internal::SectionSpec;
using config_internal::Value;
using config_internal::ValueKind;

const char* NodeKindName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

int LineOf(const toml::source_region& r) { return static_cast<int>(r.begin.line); }
int ColumnOf(const toml::source_region& r) { return static_cast<int>(r.begin.column); }

class Parser {
 public:
  Parser(std::string file) : file_(std::move(file)) {}

  void Problem(const toml::source_region& where, std::string message) {
    diagnostics_.push_back({file_, LineOf(where), ColumnOf(where), std::move(message)});
  }
  void Problem(int line, std::string message) { diagnostics_.push_back({file_, line, 0, std::move(message)}); }

  // The node as a Value of `kind`; false (with a diagnostic) when it is not one.
  bool ToValue(const toml::node& node, ValueKind kind, const std::string& path, Value* out) {
    out->kind = kind;
    bool ok = false;
    switch (kind) {
      case ValueKind::kBoolean:
        if ((ok = node.is_boolean())) out->boolean = node.as_boolean()->get();
        break;
      case ValueKind::kInteger:
        if ((ok = node.is_integer())) out->integer = node.as_integer()->get();
        break;
      case ValueKind::kNumber:
        if (node.is_integer()) {
          ok = true;
          out->number = static_cast<double>(node.as_integer()->get());
        } else if ((ok = node.is_floating_point())) {
          out->number = node.as_floating_point()->get();
        }
        break;
      case ValueKind::kString:
        if ((ok = node.is_string())) out->string = node.as_string()->get();
        break;
      case ValueKind::kStringList:
        if (const toml::array* array = node.as_array()) {
          ok = true;
          for (const toml::node& element : *array) {
            if (!element.is_string()) {
              Problem(element.source(), path + " must be an array of strings, but holds " + NodeKindName(element));
              return false;
            }
            out->list.push_back(element.as_string()->get());
          }
        }
        break;
    }
    if (!ok) {
      Problem(node.source(), path + " must be " + config_internal::ValueKindName(kind) + ", not " + NodeKindName(node));
    }
    return ok;
  }

  // Applies every key of `table` through `keys`; `where` names the table in messages
  // ("[camera]", "[[target]]"), `prefix` starts each key's path ("camera.").
  template <typename S>
  void ApplyTable(const toml::table& table, const std::vector<KeySpec<S>>& keys, const std::string& where,
                  const std::string& prefix, S* into) {
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      const auto spec = std::find_if(keys.begin(), keys.end(), [&](const KeySpec<S>& k) { return k.name == name; });
      if (spec == keys.end()) {
        Problem(key.source(), "unknown key '" + name + "' in " + where + Hint(name, keys));
        continue;
      }
      const std::string path = prefix + name;
      lines_[path] = LineOf(key.source());
      Value value;
      if (!ToValue(node, spec->kind, path, &value)) continue;
      const std::string problem = spec->apply(value, into);
      if (!problem.empty()) Problem(node.source(), path + " " + problem);
    }
  }

  // " (did you mean 'port'?)", or " (it belongs in [camera])", or "".
  template <typename S>
  std::string Hint(const std::string& name, const std::vector<KeySpec<S>>& keys) {
    const std::string_view close = ClosestName(name, config_internal::KeyNames(keys));
    if (!close.empty()) return " (did you mean '" + std::string(close) + "'?)";
    for (const SectionSpec& s : config_internal::DaemonSections()) {
      for (const auto& k : s.keys) {
        if (k.name == name) return " (it belongs in [" + std::string(s.name) + "])";
      }
    }
    for (const auto& k : config_internal::TargetKeys()) {
      if (k.name == name) return " (it belongs in [[target]])";
    }
    return "";
  }

  void ParseTargets(const toml::node& node, DaemonConfig* config) {
    const toml::array* array = node.as_array();
    targets_line_ = LineOf(node.source());
    if (array != nullptr && array->empty()) {  // "target = []": CrossCheck names it
      config->targets.clear();
      return;
    }
    if (array == nullptr || !array->is_array_of_tables()) {
      Problem(node.source(), node.is_table() ? "[target] must be written [[target]]: one table per receiver"
                                             : "target must be an array of tables: write each receiver as [[target]]");
      return;
    }
    config->targets.clear();
    for (size_t i = 0; i < array->size(); ++i) {
      const toml::table& table = *array->get(i)->as_table();
      TargetConfig target;
      target.name = config_internal::DefaultTargetName(i);
      const std::string prefix = "target." + std::to_string(i) + ".";
      lines_[prefix] = LineOf(table.source());
      ApplyTable(table, config_internal::TargetKeys(), "[[target]]", prefix, &target);
      config->targets.push_back(std::move(target));
    }
  }

  void ParseRoot(const toml::table& root, DaemonConfig* config) {
    const auto& sections = config_internal::DaemonSections();
    for (auto&& [key, node] : root) {
      const std::string name(key.str());
      if (name == config_internal::kTargetArray) {
        ParseTargets(node, config);
        continue;
      }
      const auto section =
          std::find_if(sections.begin(), sections.end(), [&](const SectionSpec& s) { return s.name == name; });
      if (section == sections.end()) {
        const std::string_view close = ClosestName(name, config_internal::TopLevelNames());
        std::string hint;
        if (!close.empty()) {
          hint = close == config_internal::kTargetArray ? " (did you mean [[target]]?)"
                                                        : " (did you mean [" + std::string(close) + "]?)";
        }
        if (node.is_table() || node.is_array_of_tables()) {
          Problem(key.source(), "unknown table [" + name + "]" + hint);
        } else {
          Problem(key.source(), "unknown key '" + name + "' at the top level" +
                                    (hint.empty() ? Hint(name, config_internal::TargetKeys()) : hint));
        }
        continue;
      }
      const toml::table* table = node.as_table();
      if (table == nullptr) {
        Problem(node.source(), name + " must be a table: write [" + name + "] and its keys below it");
        continue;
      }
      ApplyTable(*table, section->keys, "[" + name + "]", name + ".", config);
    }
  }

  int LineOfPath(const std::string& path) const {
    const auto it = lines_.find(path);
    return it == lines_.end() ? 0 : it->second;
  }

  void CrossCheck(const DaemonConfig& config) {
    for (const auto& p : config_internal::CrossCheck(config)) {
      int line = 0;
      if (p.target_index >= 0) {
        const std::string prefix = "target." + std::to_string(p.target_index) + ".";
        line = LineOfPath(prefix + p.key);
        if (line == 0) line = LineOfPath(prefix);
      } else if (!p.key.empty()) {
        line = LineOfPath(p.section + "." + p.key);
        if (line == 0 && p.key == "reconnect_max_s") line = LineOfPath("camera.reconnect_min_s");
      }
      if (line == 0 && p.section == "target") line = targets_line_;
      Problem(line, p.message);
    }
  }

  std::vector<ConfigDiagnostic>& diagnostics() { return diagnostics_; }

  // The diagnostics in line order, appended to *out (when not null); `config` when
  // there are none, else InvalidArgument holding them all.
  Result<DaemonConfig> Finish(std::vector<ConfigDiagnostic>* out, const DaemonConfig& config) {
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                     [](const ConfigDiagnostic& a, const ConfigDiagnostic& b) { return a.line < b.line; });
    if (out != nullptr) out->insert(out->end(), diagnostics_.begin(), diagnostics_.end());
    if (diagnostics_.empty()) return config;
    std::string message;
    for (const ConfigDiagnostic& d : diagnostics_) {
      if (!message.empty()) message += "\n";
      message += FormatDiagnostic(d);
    }
    return Status::InvalidArgument(message);
  }

 private:
  std::string file_;
  std::vector<ConfigDiagnostic> diagnostics_;
  std::map<std::string, int> lines_;  // key path -> line; "target.N." -> its table's line
  int targets_line_ = 0;
};

}  // namespace

Result<DaemonConfig> ParseDaemonConfig(std::string_view text, const std::string& file_name,
                                       std::vector<ConfigDiagnostic>* diagnostics) {
  Parser parser(file_name);
  DaemonConfig config;
  if (std::optional<ConfigDiagnostic> refused = config_internal::CheckTextLimits(text, file_name)) {
    parser.diagnostics().push_back(std::move(*refused));
    return parser.Finish(diagnostics, config);
  }
  toml::parse_result parsed = toml::parse(text, std::string_view(file_name));
  if (!parsed) {
    const toml::parse_error& error = parsed.error();
    parser.Problem(error.source(), "not valid TOML: " + std::string(error.description()));
  } else {
    parser.ParseRoot(parsed.table(), &config);
    parser.CrossCheck(config);
  }
  return parser.Finish(diagnostics, config);
}

Result<DaemonConfig> LoadDaemonConfig(const std::string& path, std::vector<ConfigDiagnostic>* diagnostics) {
  Result<std::string> text = config_internal::ReadConfigText(path);
  if (!text.ok()) return text.status();
  return ParseDaemonConfig(*text, path, diagnostics);
}

}  // namespace depthcap
