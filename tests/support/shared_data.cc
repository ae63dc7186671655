#include "tests/support/shared_data.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace depthcap::testing {

std::string SharedDataDir() {
  if (const char* env = std::getenv("DEPTHCAP_SHARED_DATA"); env && *env) return env;
  return std::string(DEPTHCAP_SOURCE_DIR) + "/../shared/data";
}

std::string SharedDataOrSkip(const std::string& relative) {
  const std::string path = SharedDataDir() + "/" + relative;
  if (std::filesystem::exists(path)) return path;
  std::printf(
      "SKIPPED: %s not found (the real recordings live in ../shared/data beside "
      "the repository; set DEPTHCAP_SHARED_DATA to point elsewhere)\n",
      path.c_str());
  std::fflush(stdout);
  std::_Exit(77);
}

}  // namespace depthcap::testing
