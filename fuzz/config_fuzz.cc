// Fuzz target: depthcapd's TOML through ParseDaemonConfig. Properties: a refused
// input has a diagnostic; an accepted configuration prints (DaemonConfigToToml) to
// TOML that parses back to an equal one. Every input goes to the parser as it is:
// what toml++ cannot take (deep nesting, non-ASCII keys, bad header starts) the
// config's own text limits must refuse first (lib/config/text_limits.h).
#include "fuzz/fuzz_input.h"
#include "lib/config/daemon_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const std::string_view text = fuzz::AsText(data, size);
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
