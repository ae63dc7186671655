// The depthcap CLI's commands. Each command lives in its own cmd_<name>.cc and
// registers itself with a static CommandRegistration, so adding a command touches no
// other file:
//
//   static int RunInspect(const std::vector<std::string>& args);
//   static const CommandRegistration kInspect{"inspect", "RECORDING --frame N --png OUT.png",
//                                             "draw what each stage did on one frame", RunInspect};
//
// A command made of subcommands (depthcap db create ...) registers their table
// instead of one function; the registry dispatches to them.
//
// --help is the registry's: `depthcap NAME --help` (or -h, anywhere among the
// arguments) prints "usage: depthcap NAME USAGE" and the summary on stdout and exits
// 0 without running the command, and `depthcap NAME SUB --help` the same for a
// subcommand, so no command can lack it. A command with a fuller help text of its own
// registers with Help::kOwn and must then print it and return 0 itself (the
// cli_help_* tests run --help on every command and subcommand).
//
// A command returns the process exit code: 0 success, 1 failure (already reported on
// stderr, naming the file and what is wrong), 2 bad usage.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace depthcap::app {

using CommandFn = int (*)(const std::vector<std::string>& args);

// Who answers --help: the registry (the usage line and summary) or the command.
enum class Help { kGeneric, kOwn };

struct Subcommand {
  std::string name;
  std::string usage;    // the arguments; each further line is another form
  std::string summary;  // one line
  CommandFn run;
};

struct Command {
  std::string name;
  std::string usage;                    // the arguments, as shown in help
  std::string summary;                  // one line
  CommandFn run = nullptr;              // null for a command of subcommands
  std::vector<Subcommand> subcommands;  // in the order registered
  Help help = Help::kGeneric;
};

// Registers a command at static-initialisation time.
struct CommandRegistration {
  CommandRegistration(const char* name, const char* usage, const char* summary, CommandFn run,
                      Help help = Help::kGeneric);
  // A command of subcommands: `depthcap NAME SUB ARGS...` runs SUB's function on ARGS.
  CommandRegistration(const char* name, const char* summary, std::vector<Subcommand> subcommands);
};

// All registered commands, sorted by name.
std::vector<Command> RegisteredCommands();

// Runs `depthcap NAME ARGS...` (help, dispatch to a subcommand, the exit code). An
// unknown NAME or subcommand is 2 with one line on stderr naming it, with the closest
// name when one is close ("did you mean 'db enroll'?"), and a pointer to --help.
int RunCommand(const std::string& name, const std::vector<std::string>& args);

// "usage: depthcap COMMAND [ARGS]" and every command with its summary and usage.
void PrintCommandList(std::FILE* out);

// Every command and subcommand name ("db create"), one per line: `depthcap help
// --commands`, for scripts and the help tests.
void PrintCommandNames(std::FILE* out);

}  // namespace depthcap::app
