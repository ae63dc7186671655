#include "tests/platform/openni/test_recordings.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tests/support/mat_writer.h"

namespace depthcap::testing {

uint16_t GeneratedDepth(int i, int u, int v) {
  const int left = 100 + 7 * i;
  if (u < left || u >= left + 120 || v < 60 || v >= 420) return 0;
  return static_cast<uint16_t>(1500 + 3 * (u - left) + v + 11 * i);
}

std::string WriteGeneratedFrames(int frames) {
  const std::string dir = MakeTempDir();
  for (int i = 0; i < frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%03d.u16", i);
    std::ofstream out(dir + name, std::ios::binary);
    for (int v = 0; v < kRawHeight; ++v) {
      for (int u = 0; u < kRawWidth; ++u) {
        const uint16_t d = GeneratedDepth(i, u, v);
        const char bytes[2] = {static_cast<char>(d & 0xff), static_cast<char>(d >> 8)};
        out.write(bytes, 2);
      }
    }
  }
  return dir;
}

std::string RawUri(const std::string& dir, const std::string& extra) {
  return "depthcap-virtual://raw?dir=" + dir + extra;
}

}  // namespace depthcap::testing
