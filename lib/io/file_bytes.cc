#include "lib/io/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace depthcap {
namespace {

Status OpenError(const std::string& path, int err) {
  if (err == ENOENT) return Status::NotFound(path + ": no such file");
  return Status::IOError(path + ": cannot open: " + std::strerror(err));
}

template <typename Container>
Result<Container> ReadAll(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Status::IOError(path + ": is a folder, not a file");
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return OpenError(path, errno);
  Container out;
  char buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
    out.insert(out.end(), buffer, buffer + n);
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) return Status::IOError(path + ": read failed: " + std::strerror(err));
  return out;
}

}  // namespace

Result<std::vector<uint8_t>> ReadFileBytes(const std::string& path) { return ReadAll<std::vector<uint8_t>>(path); }

Result<std::string> ReadFileText(const std::string& path) { return ReadAll<std::string>(path); }

}  // namespace depthcap
