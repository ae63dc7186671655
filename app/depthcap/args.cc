#include "app/depthcap/args.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "lib/config/did_you_mean.h"

namespace depthcap::app {

ArgParser::ArgParser(std::string command, std::vector<std::string> args)
    : command_(std::move(command)), args_(std::move(args)), used_(args_.size(), false) {}

bool ArgParser::Has(const std::string& name) const {
  if (name != "--help" && name != "-h") known_.push_back(name);
  for (const std::string& a : args_) {
    if (a == name || a.rfind(name + "=", 0) == 0) return true;
  }
  return false;
}

bool ArgParser::HelpRequested() const { return Has("--help") || Has("-h"); }

bool ArgParser::Flag(const std::string& name) {
  known_.push_back(name);
  bool found = false;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (!used_[i] && args_[i] == name) {
      used_[i] = true;
      found = true;
    }
  }
  return found;
}

std::string ArgParser::Option(const std::string& name, const std::string& fallback) {
  known_.push_back(name);
  std::string value = fallback;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i]) continue;
    if (args_[i] == name) {
      used_[i] = true;
      if (i + 1 >= args_.size()) {
        Error(name + " needs a value");
      } else {
        used_[i + 1] = true;
        value = args_[i + 1];
      }
    } else if (args_[i].rfind(name + "=", 0) == 0) {
      used_[i] = true;
      value = args_[i].substr(name.size() + 1);
    }
  }
  return value;
}

long ArgParser::IntOption(const std::string& name, long fallback, long min, long max) {
  const std::string text = Option(name, "");
  if (text.empty()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0') {
    Error(name + " takes a whole number, not '" + text + "'");
    return fallback;
  }
  if (errno == ERANGE || v < min || v > max) {
    Error(name + ": " + text + " is out of range (" + std::to_string(min) + ".." + std::to_string(max) + ")");
    return fallback;
  }
  return v;
}

double ArgParser::DoubleOption(const std::string& name, double fallback) {
  const std::string text = Option(name, "");
  if (text.empty()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') {
    Error(name + " takes a number, not '" + text + "'");
    return fallback;
  }
  return v;
}

std::vector<std::string> ArgParser::Positionals() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (!used_[i] && (args_[i].empty() || args_[i][0] != '-' || args_[i] == "-")) out.push_back(args_[i]);
  }
  return out;
}

void ArgParser::Error(const std::string& message) { errors_.push_back(message); }

std::string ArgParser::UnknownOption(const std::string& arg) const {
  const std::string name = arg.substr(0, arg.find('='));
  std::vector<std::string_view> names(known_.begin(), known_.end());
  const std::string_view closest = ClosestName(name, names);
  std::string message = "unknown option '" + name + "'";
  if (!closest.empty()) message += "; did you mean '" + std::string(closest) + "'?";
  return message + " (see 'depthcap " + command_ + " --help')";
}

bool ArgParser::Finish(size_t min_pos, size_t max_pos) {
  bool unknown = false;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (!used_[i] && !args_[i].empty() && args_[i][0] == '-' && args_[i] != "-") {
      Error(UnknownOption(args_[i]));
      unknown = true;
    }
  }
  const size_t n = Positionals().size();
  if (!unknown && n < min_pos) Error("missing argument (see 'depthcap " + command_ + " --help')");
  if (!unknown && n > max_pos) Error("too many arguments (see 'depthcap " + command_ + " --help')");
  for (const std::string& e : errors_) std::fprintf(stderr, "depthcap %s: %s\n", command_.c_str(), e.c_str());
  return errors_.empty();
}

std::vector<std::string> SplitCommaList(const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    items.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return items;
}

bool ParseNumberList(const std::string& text, int min, int max, std::set<int>* out) {
  if (text.empty()) return true;  // no list: nothing chosen
  std::set<int> parsed;
  for (const std::string& item : SplitCommaList(text)) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < min || v > max) return false;
    parsed.insert(static_cast<int>(v));
  }
  out->insert(parsed.begin(), parsed.end());
  return true;
}

}  // namespace depthcap::app
