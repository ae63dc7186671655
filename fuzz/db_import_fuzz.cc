// Fuzz target: `depthcap db import` text through ParseExportText. Property: accepted
// motions export (ExportText) to text that parses back to the same text again.
#include "fuzz/fuzz_input.h"
#include "lib/store/text_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const std::string text(fuzz::AsText(data, size));
  const Result<ImportedMotions> imported = ParseExportText(text, "input.txt");
  if (!imported.ok()) {
    DEPTHCAP_FUZZ_CHECK(imported.status().message().find("input.txt") == 0, imported.status().ToString());
    return 0;
  }
  const std::string exported = ExportText(imported->params, imported->motions);
  const Result<ImportedMotions> again = ParseExportText(exported, "exported.txt");
  DEPTHCAP_FUZZ_CHECK(again.ok(), again.status().ToString());
  DEPTHCAP_FUZZ_CHECK(ExportText(again->params, again->motions) == exported, exported);
  return 0;
}
