// What every fuzz target shares: its input as a file, for readers that take a path,
// and a check that stops the run (a crash libFuzzer records) when a property fails.
//
// Each process gets one private folder under $TMPDIR (when set), else /dev/shm (when
// there is one), else /tmp, removed at exit; the input file in it is rewritten on
// every run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace depthcap::fuzz {

// The process's private folder (created on first use).
const std::string& InputFolder();

// Writes `size` bytes of `data` to InputFolder()/name and returns the path.
std::string WriteInputFile(const std::string& name, const uint8_t* data, size_t size);

// The input as text.
inline std::string_view AsText(const uint8_t* data, size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

// Prints `what` and aborts: a property of the reader did not hold.
[[noreturn]] void PropertyFailed(const char* what, const std::string& detail);

}  // namespace depthcap::fuzz

#define DEPTHCAP_FUZZ_CHECK(condition, detail)                                \
  do {                                                                        \
    if (!(condition)) ::depthcap::fuzz::PropertyFailed(#condition, (detail)); \
  } while (0)
