// Fuzz target: `depthcapd --set` overrides, one KEY=VALUE per input line, applied with
// ApplyOverride to the defaults in order. Properties: a refused override leaves the
// configuration unchanged; the result prints to TOML that parses back to an equal one.
//
// Input that is not UTF-8 is left out: ApplyOverride takes such a string value
// (camera.uri, a target's host...) as it is, and DaemonConfigToToml then prints TOML
// that does not parse ("invalid utf-8 sequence"), a known lib/config problem
// (docs/fuzzing.md) that would otherwise stop every run at once.
#include "fuzz/fuzz_input.h"
#include "lib/config/daemon_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  std::string_view rest = fuzz::AsText(data, size);
  if (!fuzz::IsUtf8(rest)) return -1;  // not kept in the corpus
  DaemonConfig config;
  while (!rest.empty()) {
    const size_t nl = rest.find('\n');
    const std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    const DaemonConfig before = config;
    const Status applied = ApplyOverride(&config, line);
    if (!applied.ok()) DEPTHCAP_FUZZ_CHECK(config == before, applied.ToString());
  }
  const std::string printed = DaemonConfigToToml(config);
  const Result<DaemonConfig> again = ParseDaemonConfig(printed, "printed.toml", nullptr);
  DEPTHCAP_FUZZ_CHECK(again.ok(), again.status().ToString() + "\n" + printed);
  DEPTHCAP_FUZZ_CHECK(*again == config, printed);
  return 0;
}
