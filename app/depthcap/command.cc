#include "app/depthcap/command.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <string_view>

#include "lib/config/did_you_mean.h"

namespace depthcap::app {
namespace {

std::map<std::string, Command>& Registry() {
  static std::map<std::string, Command> registry;
  return registry;
}

bool AsksForHelp(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
}

// "usage: depthcap NAME LINE1\n       depthcap NAME LINE2\n..." for a multi-line usage.
void PrintUsage(std::FILE* out, const std::string& name, const std::string& usage) {
  std::istringstream lines(usage);
  std::string line;
  bool first = true;
  while (std::getline(lines, line) || first) {
    std::fprintf(out, "%s depthcap %s%s%s\n", first ? "usage:" : "      ", name.c_str(), line.empty() ? "" : " ",
                 line.c_str());
    first = false;
  }
}

void PrintSubcommands(std::FILE* out, const Command& c) {
  std::fprintf(out, "usage: depthcap %s SUBCOMMAND [ARGS]\n  %s\n\nsubcommands:\n", c.name.c_str(), c.summary.c_str());
  for (const Subcommand& s : c.subcommands) {
    std::istringstream lines(s.usage);
    std::string line;
    bool first = true;
    while (std::getline(lines, line) || first) {  // an empty usage still shows the name
      std::fprintf(out, "  %-15s %s\n", first ? s.name.c_str() : "", line.c_str());
      first = false;
    }
    std::fprintf(out, "  %-15s   %s\n", "", s.summary.c_str());
  }
  std::fprintf(out, "\n'depthcap %s SUBCOMMAND --help' shows one subcommand's usage.\n", c.name.c_str());
}

// "; did you mean 'NAME'?" for the name closest to `word`, or "" when none is close.
std::string Suggestion(const std::string& word, const std::vector<std::string>& names) {
  const std::vector<std::string_view> views(names.begin(), names.end());
  const std::string_view closest = ClosestName(word, views);
  return closest.empty() ? "" : "; did you mean '" + std::string(closest) + "'?";
}

// The name `word` most likely misspells: a command's, or a subcommand's as "db SUB".
std::string CommandSuggestion(const std::string& word) {
  std::vector<std::string> names;
  for (const auto& [name, c] : Registry()) names.push_back(name);
  std::string s = Suggestion(word, names);
  if (!s.empty()) return s;
  for (const auto& [name, c] : Registry()) {
    for (const Subcommand& sub : c.subcommands) {
      if (!Suggestion(word, {sub.name}).empty()) return "; did you mean '" + name + " " + sub.name + "'?";
    }
  }
  return "";
}

int RunSubcommand(const Command& c, const std::vector<std::string>& args) {
  if (args.empty()) {
    PrintSubcommands(stderr, c);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    PrintSubcommands(stdout, c);
    return 0;
  }
  const auto it =
      std::find_if(c.subcommands.begin(), c.subcommands.end(), [&](const Subcommand& s) { return s.name == args[0]; });
  if (it == c.subcommands.end()) {
    std::vector<std::string> names;
    for (const Subcommand& s : c.subcommands) names.push_back(s.name);
    std::fprintf(stderr, "depthcap %s: unknown subcommand '%s'%s\n'depthcap %s --help' lists the subcommands.\n",
                 c.name.c_str(), args[0].c_str(), Suggestion(args[0], names).c_str(), c.name.c_str());
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (AsksForHelp(rest)) {
    PrintUsage(stdout, c.name + " " + it->name, it->usage);
    std::printf("  %s\n", it->summary.c_str());
    return 0;
  }
  return it->run(rest);
}

}  // namespace

CommandRegistration::CommandRegistration(const char* name, const char* usage, const char* summary, CommandFn run,
                                         Help help) {
  Registry()[name] = Command{name, usage, summary, run, {}, help};
}

CommandRegistration::CommandRegistration(const char* name, const char* summary, std::vector<Subcommand> subcommands) {
  std::string usage;
  for (const Subcommand& s : subcommands) usage += (usage.empty() ? "" : "|") + s.name;
  Registry()[name] = Command{name, usage + " ...", summary, nullptr, std::move(subcommands), Help::kGeneric};
}

std::vector<Command> RegisteredCommands() {
  std::vector<Command> out;
  for (const auto& [name, c] : Registry()) out.push_back(c);
  return out;
}

int RunCommand(const std::string& name, const std::vector<std::string>& args) {
  const auto it = Registry().find(name);
  if (it == Registry().end()) {
    std::fprintf(stderr, "depthcap: unknown command '%s'%s\n'depthcap --help' lists the commands.\n", name.c_str(),
                 CommandSuggestion(name).c_str());
    return 2;
  }
  const Command& c = it->second;
  if (!c.subcommands.empty()) return RunSubcommand(c, args);
  if (c.help == Help::kGeneric && AsksForHelp(args)) {
    PrintUsage(stdout, c.name, c.usage);
    std::printf("  %s\n", c.summary.c_str());
    return 0;
  }
  return c.run(args);
}

void PrintCommandList(std::FILE* out) {
  std::fprintf(out, "usage: depthcap COMMAND [ARGS]\n\ncommands:\n");
  for (const Command& c : RegisteredCommands()) {
    std::fprintf(out, "  %-15s %s\n  %-15s   %s\n", c.name.c_str(), c.summary.c_str(), "", c.usage.c_str());
  }
  std::fprintf(out, "\n'depthcap COMMAND --help' shows a command's own options; 'depthcap --version' the release.\n");
}

void PrintCommandNames(std::FILE* out) {
  for (const Command& c : RegisteredCommands()) {
    std::fprintf(out, "%s\n", c.name.c_str());
    for (const Subcommand& s : c.subcommands) std::fprintf(out, "%s %s\n", c.name.c_str(), s.name.c_str());
  }
}

}  // namespace depthcap::app
