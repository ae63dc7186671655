#include "fuzz/fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace depthcap::fuzz {
namespace {

// $TMPDIR when set, else /dev/shm (memory) when there is one, else /tmp. Memory
// matters: a file system on disk such as ext4 flushes a file that is truncated and
// rewritten when it is closed, and that made every run of a file-reading target wait
// for the disk.
std::string Parent() {
  const char* tmp = std::getenv("TMPDIR");
  if (tmp != nullptr && *tmp != '\0') return tmp;
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0) return "/dev/shm";
  return "/tmp";
}

std::string MakeFolder() {
  std::string pattern = Parent() + "/depthcap-fuzz-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) {
    std::perror("depthcap fuzz: mkdtemp");
    std::abort();
  }
  return buffer.data();
}

void RemoveFolder() {
  std::error_code ec;
  std::filesystem::remove_all(InputFolder(), ec);
}

}  // namespace

const std::string& InputFolder() {
  // Never destroyed: RemoveFolder runs at exit, after static objects may be gone.
  static const std::string* folder = [] {
    const std::string* f = new std::string(MakeFolder());
    std::atexit(RemoveFolder);
    return f;
  }();
  return *folder;
}

std::string WriteInputFile(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = InputFolder() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(("depthcap fuzz: cannot write " + path).c_str());
    std::abort();
  }
  return path;
}

void PropertyFailed(const char* what, const std::string& detail) {
  std::fprintf(stderr, "depthcap fuzz: property failed: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace depthcap::fuzz
