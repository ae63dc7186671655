// Fuzz target: depthcapd's TOML through ParseDaemonConfig. Property: an accepted
// configuration prints (DaemonConfigToToml) to TOML that parses back to an equal one.
//
// Inputs nested deeper than kMaxNesting brackets are left out: toml++'s recursion on
// pure nesting depth is a known limit of lib/config, handled there, not the subject
// of this target.
#include "fuzz/fuzz_input.h"
#include "lib/config/daemon_config.h"

namespace {

constexpr int kMaxNesting = 32;

int MaxNesting(std::string_view text) {
  int depth = 0, deepest = 0;
  for (char c : text) {
    if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    if ((c == ']' || c == '}') && depth > 0) --depth;
  }
  return deepest;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const std::string_view text = fuzz::AsText(data, size);
  if (MaxNesting(text) > kMaxNesting) return -1;  // not kept in the corpus
  std::vector<ConfigDiagnostic> diagnostics;
  const Result<DaemonConfig> config = ParseDaemonConfig(text, "input.toml", &diagnostics);
  if (!config.ok()) {
    DEPTHCAP_FUZZ_CHECK(!diagnostics.empty(), config.status().ToString());
    return 0;
  }
  const std::string printed = DaemonConfigToToml(*config);
  const Result<DaemonConfig> again = ParseDaemonConfig(printed, "printed.toml", nullptr);
  DEPTHCAP_FUZZ_CHECK(again.ok(), again.status().ToString() + "\n" + printed);
  DEPTHCAP_FUZZ_CHECK(*again == *config, printed);
  return 0;
}
