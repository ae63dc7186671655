// depthcap: the command-line tool for technicians and developers. Each subcommand is a
// small driver that runs one part of the pipeline on real input (see command.h).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "app/depthcap/command.h"

int main(int argc, char** argv) {
  // The per-frame stages run on the calling thread: OpenCV's own worker pool adds
  // nothing at these image sizes and stalls under qemu's user-mode emulation.
  cv::setNumThreads(0);
  const std::string first = argc < 2 ? "" : argv[1];
  if (first == "help" && argc == 3 && std::string(argv[2]) == "--commands") {
    depthcap::app::PrintCommandNames(stdout);
    return 0;
  }
  if (first == "--version" && argc == 2) {
    std::printf("depthcap %s\n", DEPTHCAP_VERSION);
    return 0;
  }
  if (argc < 2 || first == "--help" || first == "-h" || first == "help") {
    depthcap::app::PrintCommandList(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  try {
    return depthcap::app::RunCommand(first, std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "depthcap %s: %s\n", argv[1], e.what());
    return 1;
  }
}
