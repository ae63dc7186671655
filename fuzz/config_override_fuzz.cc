// Fuzz target: `depthcapd --set` overrides, one KEY=VALUE per input line, applied with
// ApplyOverride to the defaults in order. Properties: a refused override leaves the
// configuration unchanged; the result prints to TOML that parses back to an equal one.
// Every input is used as it is (bytes that are not UTF-8 included).
//
// Printing and parsing back a whole configuration is most of the cost of a run, so it
// is done for a result that differs from the defaults; the defaults' round trip is
// checked once, at the first run.
#include "fuzz/fuzz_input.h"
#include "lib/config/daemon_config.h"

namespace {

void CheckRoundTrip(const depthcap::DaemonConfig& config) {
  using namespace depthcap;
  const std::string printed = DaemonConfigToToml(config);
  const Result<DaemonConfig> again = ParseDaemonConfig(printed, "printed.toml", nullptr);
  DEPTHCAP_FUZZ_CHECK(again.ok(), again.status().ToString() + "\n" + printed);
  DEPTHCAP_FUZZ_CHECK(*again == config, printed);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  static const DaemonConfig defaults = [] {
    DaemonConfig d;
    CheckRoundTrip(d);
    return d;
  }();
  std::string_view rest = fuzz::AsText(data, size);
  DaemonConfig config;
  while (!rest.empty()) {
    const size_t nl = rest.find('\n');
    const std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    const DaemonConfig before = config;
    const Status applied = ApplyOverride(&config, line);
    if (!applied.ok()) DEPTHCAP_FUZZ_CHECK(config == before, applied.ToString());
  }
  if (!(config == defaults)) CheckRoundTrip(config);
  return 0;
}
