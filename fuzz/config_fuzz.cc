// Fuzz target: depthcapd's TOML through ParseDaemonConfig. Property: an accepted
// configuration prints (DaemonConfigToToml) to TOML that parses back to an equal one.
//
// Two kinds of input are left out, known lib/config problems handled there
// (docs/fuzzing.md), which would otherwise stop every run at once:
//   - nested deeper than kMaxNesting brackets: toml++ recurses on pure nesting depth;
//   - a key that starts with a character no key may start with, after '[', '[[' or
//     '.' ("[[|arget]]", "[\0"), or any control character (other than tab, CR, LF)
//     or byte past ASCII: toml++ then fails the TOML_ASSERT_ASSUME in its parse_key
//     (an assert here; __builtin_assume, undefined behaviour, in a release build).
//     LikelyBadKeyStart over-approximates it.
#include <cctype>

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

bool PlainAscii(std::string_view text) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x7f || (u < 0x20 && c != '\t' && c != '\n' && c != '\r')) return false;
  }
  return true;
}

bool KeyStart(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '"' || c == '\'';
}

// A table header ('[' or '[[' first on its line) or a dotted key part ('.') whose key
// does not start with a bare-key character or a quote.
bool LikelyBadKeyStart(std::string_view text) {
  bool line_start = true;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool header = line_start && c == '[';
    if (c == '\n')
      line_start = true;
    else if (c != ' ' && c != '\t')
      line_start = false;
    if (!header && c != '.') continue;
    size_t j = i + 1;
    if (header && j < text.size() && text[j] == '[') ++j;
    while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
    if (j == text.size() || !KeyStart(text[j])) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const std::string_view text = fuzz::AsText(data, size);
  if (MaxNesting(text) > kMaxNesting || !PlainAscii(text) || LikelyBadKeyStart(text))
    return -1;  // not kept in the corpus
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
