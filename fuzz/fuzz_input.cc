#include "fuzz/fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace depthcap::fuzz {
namespace {

std::string MakeFolder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/depthcap-fuzz-XXXXXX";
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

bool IsUtf8(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    size_t length = 0;
    uint32_t code = 0, least = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      length = 2, code = c & 0x1fu, least = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      length = 3, code = c & 0x0fu, least = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      length = 4, code = c & 0x07u, least = 0x10000;
    } else {
      return false;
    }
    if (text.size() - i < length) return false;
    for (size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xc0) != 0x80) return false;
      code = code << 6 | (byte(i + k) & 0x3fu);
    }
    if (code < least || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += length;
  }
  return true;
}

void PropertyFailed(const char* what, const std::string& detail) {
  std::fprintf(stderr, "depthcap fuzz: property failed: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace depthcap::fuzz
