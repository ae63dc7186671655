// depthcap: the command-line tool for technicians and developers. Each subcommand is a
// small driver that runs one part of the pipeline on real input (see command.h).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "app/depthcap/command.h"

namespace depthcap::app {
namespace {
std::map<std::string, Command>& Registry() {
  static std::map<std::string, Command> registry;
  return registry;
}

void PrintHelp(std::FILE* out) {
  std::fprintf(out, "usage: depthcap COMMAND [ARGS]\n\ncommands:\n");
  for (const Command& c : RegisteredCommands()) {
    std::fprintf(out, "  %-15s %s\n  %-15s   %s\n", c.name.c_str(), c.summary.c_str(), "", c.usage.c_str());
  }
  std::fprintf(out, "\n'depthcap COMMAND --help' shows a command's own options.\n");
}
}  // namespace

CommandRegistration::CommandRegistration(const char* name, const char* usage, const char* summary,
                                         CommandFn run) {
  Registry()[name] = Command{name, usage, summary, run};
}

std::vector<Command> RegisteredCommands() {
  std::vector<Command> out;
  for (const auto& [name, c] : Registry()) out.push_back(c);
  return out;
}

}  // namespace depthcap::app

int main(int argc, char** argv) {
  using depthcap::app::Registry;
  // The per-frame stages run on the calling thread: OpenCV's own worker pool adds
  // nothing at these image sizes and stalls under qemu's user-mode emulation.
  cv::setNumThreads(0);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "help") {
    depthcap::app::PrintHelp(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const auto it = Registry().find(argv[1]);
  if (it == Registry().end()) {
    std::fprintf(stderr, "depthcap: unknown command '%s'\n\n", argv[1]);
    depthcap::app::PrintHelp(stderr);
    return 2;
  }
  try {
    return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "depthcap %s: %s\n", argv[1], e.what());
    return 1;
  }
}
