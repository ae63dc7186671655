// Command-line overrides "section.key=value" through the key tables of config_keys.h.
#include <algorithm>
#include <charconv>
#include <cstdlib>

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

std::string Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return std::string(s);
}

// The override's text as a Value of `kind`; "" or the problem.
std::string ParseValue(const std::string& text, ValueKind kind, Value* out) {
  out->kind = kind;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  switch (kind) {
    case ValueKind::kBoolean:
      if (text == "true" || text == "false") {
        out->boolean = text == "true";
        return "";
      }
      break;
    case ValueKind::kInteger: {
      const auto [ptr, ec] = std::from_chars(begin, end, out->integer);
      if (ec == std::errc() && ptr == end && !text.empty()) return "";
      break;
    }
    case ValueKind::kNumber: {
      const auto [ptr, ec] = std::from_chars(begin, end, out->number);
      if (ec == std::errc() && ptr == end && !text.empty()) return "";
      break;
    }
    case ValueKind::kString: out->string = text; return "";
    case ValueKind::kStringList: {
      size_t start = 0;
      while (start <= text.size() && !text.empty()) {
        size_t comma = text.find(',', start);
        if (comma == std::string::npos) comma = text.size();
        out->list.push_back(Trim(std::string_view(text).substr(start, comma - start)));
        start = comma + 1;
      }
      return "";
    }
  }
  return std::string("must be ") + config_internal::ValueKindName(kind) + ", not '" + text + "'";
}

template <typename S>
Status ApplyKey(const std::vector<KeySpec<S>>& keys, const std::string& key, const std::string& path_prefix,
                const std::string& where, const std::string& text, S* into) {
  const auto spec = std::find_if(keys.begin(), keys.end(), [&](const KeySpec<S>& k) { return k.name == key; });
  if (spec == keys.end()) {
    const std::string_view close = ClosestName(key, config_internal::KeyNames(keys));
    return Status::InvalidArgument("unknown key '" + key + "' in " + where +
                                   (close.empty() ? "" : " (did you mean '" + std::string(close) + "'?)"));
  }
  Value value;
  std::string problem = ParseValue(text, spec->kind, &value);
  if (problem.empty()) problem = spec->apply(value, into);
  if (!problem.empty()) return Status::InvalidArgument(path_prefix + key + " " + problem);
  return Status::Ok();
}

// "target.<INDEX|NAME>.key=value" on *config.
Status ApplyTargetOverride(DaemonConfig* config, const std::string& path, const std::string& text) {
  const size_t dot1 = path.find('.');
  const size_t dot2 = path.find('.', dot1 + 1);
  if (dot2 == std::string::npos) {
    return Status::InvalidArgument("a target key is written target.INDEX.key or target.NAME.key, not '" + path + "'");
  }
  const std::string selector = path.substr(dot1 + 1, dot2 - dot1 - 1);
  const std::string key = path.substr(dot2 + 1);
  size_t index = config->targets.size();
  if (!selector.empty() && selector.find_first_not_of("0123456789") == std::string::npos) {
    const auto [ptr, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), index);
    if (ec != std::errc() || index > config->targets.size()) {
      return Status::InvalidArgument("there is no target " + selector + " (targets are numbered from 0; " +
                                     std::to_string(config->targets.size()) + " adds one)");
    }
  } else {
    const auto named = std::find_if(config->targets.begin(), config->targets.end(),
                                    [&](const TargetConfig& t) { return t.name == selector; });
    if (named == config->targets.end()) {
      return Status::InvalidArgument("there is no target named '" + selector + "'");
    }
    index = static_cast<size_t>(named - config->targets.begin());
  }
  if (index == config->targets.size()) {
    TargetConfig added;
    added.name = config_internal::DefaultTargetName(index);
    config->targets.push_back(std::move(added));
  }
  return ApplyKey(config_internal::TargetKeys(), key, "target." + std::to_string(index) + ".", "[[target]]", text,
                  &config->targets[index]);
}

// KEY = `path` ("camera.uri", "target.0.port") set to `text` on *config, checked as
// the file's key is, then the checks between keys; InvalidArgument naming the key
// (without the override's text), *config unchanged.
Status ApplyPath(DaemonConfig* config, const std::string& path, const std::string& text) {
  const size_t dot = path.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == path.size()) {
    return Status::InvalidArgument("expected section.key=value");
  }
  const std::string section_name = path.substr(0, dot);
  DaemonConfig changed = *config;
  Status status;
  if (section_name == config_internal::kTargetArray) {
    status = ApplyTargetOverride(&changed, path, text);
  } else {
    const auto& sections = config_internal::DaemonSections();
    const auto section =
        std::find_if(sections.begin(), sections.end(), [&](const SectionSpec& s) { return s.name == section_name; });
    if (section == sections.end()) {
      const std::string_view close = ClosestName(section_name, config_internal::TopLevelNames());
      status = Status::InvalidArgument("unknown section '" + section_name + "'" +
                                       (close.empty() ? "" : " (did you mean '" + std::string(close) + "'?)"));
    } else {
      status =
          ApplyKey(section->keys, path.substr(dot + 1), section_name + ".", "[" + section_name + "]", text, &changed);
    }
  }
  if (status.ok()) {
    const auto problems = config_internal::CrossCheck(changed);
    if (!problems.empty()) status = Status::InvalidArgument(problems.front().message);
  }
  DEPTHCAP_RETURN_IF_ERROR(status);
  *config = std::move(changed);
  return Status::Ok();
}

std::string OverrideContext(std::string_view assignment) {
  constexpr size_t kShown = 96;  // of the assignment, in messages
  return "override '" + std::string(assignment.substr(0, kShown)) + (assignment.size() > kShown ? "...'" : "'");
}

}  // namespace

Status CheckOverrideSyntax(std::string_view assignment) {
  const size_t equals = assignment.find('=');
  const std::string path = Trim(assignment.substr(0, equals == std::string_view::npos ? 0 : equals));
  const size_t dot = path.find('.');
  if (equals == std::string_view::npos || dot == std::string::npos || dot == 0 || dot + 1 == path.size()) {
    return Status::InvalidArgument(OverrideContext(assignment) + ": expected section.key=value");
  }
  return Status::Ok();
}

Status ApplyOverride(DaemonConfig* config, std::string_view assignment) {
  const std::string context = OverrideContext(assignment);
  // As in a file: the printed config must be UTF-8 text to parse again.
  if (const std::optional<std::string> problem = config_internal::FirstUtf8Problem(assignment)) {
    return Status::InvalidArgument(context + ": " + *problem + ": an override must be UTF-8 text");
  }
  DEPTHCAP_RETURN_IF_ERROR(CheckOverrideSyntax(assignment));
  const size_t equals = assignment.find('=');
  const Status status = ApplyPath(config, Trim(assignment.substr(0, equals)), Trim(assignment.substr(equals + 1)));
  if (!status.ok()) return Status::InvalidArgument(context + ": " + status.message());
  return Status::Ok();
}

Status ApplyKeyValue(DaemonConfig* config, std::string_view key, std::string_view value) {
  if (const std::optional<std::string> problem = config_internal::FirstUtf8Problem(value)) {
    return Status::InvalidArgument(std::string(key) + ": " + *problem + ": must be UTF-8 text");
  }
  return ApplyPath(config, std::string(key), std::string(value));
}

}  // namespace depthcap
