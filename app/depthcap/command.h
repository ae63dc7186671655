// The depthcap CLI's commands. Each command lives in its own cmd_<name>.cc and
// registers itself with a static CommandRegistration, so adding a command touches no
// other file:
//
//   static int RunInspect(const std::vector<std::string>& args);
//   static const CommandRegistration kInspect{"inspect", "RECORDING --frame N --png OUT.png",
//                                             "draw what each stage did on one frame", RunInspect};
//
// A command returns the process exit code: 0 success, 1 failure (already reported on
// stderr, naming the file and what is wrong), 2 bad usage.
#pragma once

#include <string>
#include <vector>

namespace depthcap::app {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
  std::string name;
  std::string usage;    // the arguments, as shown in help
  std::string summary;  // one line
  CommandFn run;
};

// Registers a command at static-initialisation time.
struct CommandRegistration {
  CommandRegistration(const char* name, const char* usage, const char* summary, CommandFn run);
};

// All registered commands, sorted by name.
std::vector<Command> RegisteredCommands();

}  // namespace depthcap::app
