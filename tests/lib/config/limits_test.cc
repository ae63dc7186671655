// The limits a config's text must keep before the TOML parser runs (text_limits.h),
// the encoding rules, and the per-key bounds of string values.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "lib/config/daemon_config.h"

using namespace depthcap;

namespace {

struct Parsed {
  Result<DaemonConfig> config = Status::InvalidArgument("not parsed");
  std::vector<ConfigDiagnostic> diagnostics;
  std::string Dump() const {
    std::string s;
    for (const auto& d : diagnostics) s += FormatDiagnostic(d) + "\n";
    return s;
  }
};

Parsed Parse(const std::string& text) {
  Parsed p;
  p.config = ParseDaemonConfig(text, "t.toml", &p.diagnostics);
  return p;
}

// Refused with exactly one diagnostic, on `line`, holding every fragment.
void CheckRefused(const std::string& text, int line, std::vector<std::string> fragments) {
  const Parsed p = Parse(text);
  INFO(p.Dump());
  CHECK_FALSE(p.config.ok());
  REQUIRE(p.diagnostics.size() == 1);
  CHECK(p.diagnostics[0].line == line);
  CHECK(p.diagnostics[0].file == "t.toml");
  fragments.push_back("not parsed");
  for (const std::string& f : fragments) {
    INFO(f);
    CHECK(p.diagnostics[0].message.find(f) != std::string::npos);
    CHECK(p.config.status().message().find(f) != std::string::npos);
  }
}

std::string Repeat(const std::string& piece, size_t n, const std::string& separator = "") {
  std::string s;
  for (size_t i = 0; i < n; ++i) s += (i > 0 ? separator : "") + piece;
  return s;
}

bool Mentions(const Parsed& p, const std::string& fragment) { return p.Dump().find(fragment) != std::string::npos; }

}  // namespace

TEST_CASE("A key of 150000 dotted parts is refused, not parsed into a stack overflow", "[config][limits]") {
  // 300 KB: beyond the file limit already; each smaller limit is met on its own below.
  CheckRefused("# deep\n" + Repeat("a", 150000, ".") + " = 1\n", 0, {"is 300011 bytes", "at most 65536 bytes"});
  CheckRefused("# deep\n" + Repeat("a", 30000, ".") + " = 1\n", 2, {"60003 bytes long", "8192 bytes per line"});
  CheckRefused("# deep\n" + Repeat("a", 4000, ".") + " = 1\n", 2, {"a key nests deeper than 8 levels"});
}

TEST_CASE("Nesting beyond 8 levels is refused with its line", "[config][limits]") {
  // Within the file and line limits: only the nesting limit stops these.
  CheckRefused("[camera]\n" + Repeat("a", 9, ".") + " = 1\n", 2, {"nests deeper than 8 levels"});
  CheckRefused("[" + Repeat("a", 9, ".") + "]\n", 1, {"nests deeper than 8 levels"});
  CheckRefused("[a.b.c.d]\ne.f.g.h.i = 1\n", 2, {"nests deeper than 8"});
  CheckRefused("a = " + Repeat("[", 9) + Repeat("]", 9) + "\n", 1, {"value nests deeper than 8"});
  CheckRefused("a = {b = {c = {d = {e = {f = {g = {h = 1}}}}}}}\n", 1, {"nests deeper than 8"});
  // 20000 arrays, one per line: small lines, a small file, too deep for the parser.
  CheckRefused("x = 1\na = " + Repeat("[", 20000, "\n") + "\n", 9, {"value nests deeper than 8"});
  // Eight levels are parsed (and then refused for their meaning, not their shape).
  const Parsed eight = Parse(Repeat("a", 8, ".") + " = 1\nb = " + Repeat("[", 7) + Repeat("]", 7) + "\n");
  CHECK_FALSE(Mentions(eight, "not parsed"));
  CHECK(Mentions(eight, "t.toml:1: unknown table [a]"));
}

TEST_CASE("Keys longer than 64 bytes, over-long lines and too many entries are refused", "[config][limits]") {
  CheckRefused("[camera]\n" + std::string(65, 'k') + " = 1\n", 2, {"key is longer than 64 bytes"});
  CheckRefused("\"" + std::string(70, 'k') + "\" = 1\n", 1, {"key is longer than 64 bytes"});
  CheckRefused("# a comment\n#" + std::string(9000, '-') + "\n", 2, {"9001 bytes long", "8192"});
  CheckRefused("a = [\n" + Repeat("1,", 2100, "\n") + "]\n", 2049, {"more than 2048 entries"});
  std::string keys;
  for (int i = 0; i < 2100; ++i) keys += "k" + std::to_string(i) + " = 1\n";
  CheckRefused(keys, 2049, {"more than 2048 entries"});
}

TEST_CASE("A file beyond 64 KiB is refused before it is parsed or read whole", "[config][limits]") {
  // 10^6 targets: 11 MB of TOML that the parser would take hundreds of MB to hold.
  const std::string targets = Repeat("[[target]]\n", 1000000);
  const Parsed p = Parse(targets);
  INFO(p.Dump());
  REQUIRE(p.diagnostics.size() == 1);
  CHECK(p.diagnostics[0].line == 0);
  CHECK(p.diagnostics[0].message.find("at most 65536 bytes") != std::string::npos);

  const std::string path = "limits_test_targets.toml";
  { std::ofstream(path, std::ios::binary) << targets; }
  std::vector<ConfigDiagnostic> diagnostics;
  const Result<DaemonConfig> loaded = LoadDaemonConfig(path, &diagnostics);
  std::remove(path.c_str());
  CHECK_FALSE(loaded.ok());
  CHECK(loaded.status().message() == path +
                                         ": is 65537 bytes or more; a config may be at most 65536 bytes "
                                         "(the file was not parsed)");
  // Just within the limit: parsed (and refused for its 16+ targets, not its size).
  std::string big = "[[target]]\n" + Repeat("# filler " + std::string(90, '.'), 650, "\n") + "\n";
  REQUIRE(big.size() <= 65536);
  const Parsed fits = Parse(big);
  CHECK_FALSE(Mentions(fits, "not parsed"));
  CHECK(fits.config.ok());
}

TEST_CASE("Non-ASCII outside strings is refused before the parser", "[config][limits]") {
  // toml++ 3.3.0 reaches an unreachable point for U+00C0 in a bare key (its issue 190).
  CheckRefused("a\xC3\x80 = 1\n", 1, {"bare key holds the non-ASCII character U+00C0", "A-Z a-z 0-9 _ and -"});
  CheckRefused("[camera]\nrealtime = \xE2\x80\x83true\n", 2, {"U+2003 is outside a quoted string"});
  CheckRefused("[caméra]\n", 1, {"U+00E9"});
  CheckRefused("x = 1\n[[target]]\nport = 9000\xC2\xA0\n", 3, {"U+00A0"});
}

TEST_CASE("A quote inside a bare value or key does not start a string", "[config][limits]") {
  // Found by fuzzing: toml++ reads "0\"..." as one bare value up to a terminator and
  // reaches its unreachable point on the U+0498 (is_non_ascii_horizontal_whitespace).
  CheckRefused("[camera]\nuri =0\"depth\xD2\x98x\n", 2, {"U+0498 is outside a quoted string"});
  CheckRefused("x = true'\xC3\x80'\n", 1, {"U+00C0 is outside a quoted string"});
  CheckRefused("a\"\xC3\x80\" = 1\n", 1, {"U+00C0"});
}

TEST_CASE("Non-ASCII in strings, quoted keys and comments is parsed as before", "[config][limits]") {
  const Parsed p = Parse(
      "\xEF\xBB\xBF# Kinect im Flur, Gerät 2 — ünïcödé 😀\n"
      "[camera]\nuri = \"depthcap-virtual://synthetic?label=café\"  # é\n"
      "[database]\npath = '/var/lib/dépthcap/motions.db'\n"
      "runtime_dir = \"\"\"/run/dépthcap\"\"\"\n");
  INFO(p.Dump());
  REQUIRE(p.config.ok());
  CHECK(p.config->camera_uri == "depthcap-virtual://synthetic?label=café");
  CHECK(p.config->database_path == "/var/lib/dépthcap/motions.db");
  CHECK(p.config->runtime_dir == "/run/dépthcap");
  const Parsed quoted = Parse("[camera]\n\"urí\" = \"x\"\n");
  CHECK(Mentions(quoted, "t.toml:2: unknown key 'urí' in [camera]"));
  CHECK_FALSE(Mentions(quoted, "not parsed"));
}

TEST_CASE("Invalid UTF-8 anywhere is refused with its line and byte", "[config][limits]") {
  CheckRefused("[camera]\nuri = \"\xFF\"\n", 2, {"not valid UTF-8 (byte 0xFF at column 8)"});
  CheckRefused("# \xC3\n", 1, {"not valid UTF-8 (byte 0xC3"});      // truncated
  CheckRefused("# ok\n# \xC0\xAF overlong\n", 2, {"byte 0xC0"});    // overlong '/'
  CheckRefused("a = '\xE0\x80\xAF'\n", 1, {"byte 0xE0"});           // overlong, 3 bytes
  CheckRefused("a = \"\xED\xA0\x80\"\n", 1, {"byte 0xED"});         // a surrogate
  CheckRefused("a = \"\xF4\x90\x80\x80\"\n", 1, {"byte 0xF4"});     // above U+10FFFF
  CheckRefused("a = \"x\"\n\x80\n", 2, {"byte 0x80 at column 1"});  // a lone continuation
  CheckRefused("a = \"\xE2\x82\"", 1, {"byte 0xE2"});               // cut at the end
}

TEST_CASE("A table header without a name is refused before the parser", "[config][limits]") {
  // toml++ 3.3.0 asserts (in a debug build) that a header's key starts with a key
  // character; found by mutating the example config under ASan and UBSan.
  CheckRefused("[camera]\n[[# note\n", 2, {"header must start with its name"});
  CheckRefused("[ =a]\n", 1, {"header must start with its name"});
  CheckRefused("[\n", 1, {"header must start with its name"});
  CheckRefused("[[[a]]]\n", 1, {"header must start with its name"});
  CHECK(Mentions(Parse("[ [a]]\n"), "t.toml:1: not valid TOML"));
  const Parsed blank = Parse("[]\n");  // the parser's own message
  CHECK(Mentions(blank, "t.toml:1: not valid TOML"));
  CHECK_FALSE(Mentions(blank, "not parsed"));
  CHECK(Parse("[ camera ]\n[[ \"target\" ]]\n").config.ok());
}

TEST_CASE("A '}' where an array element belongs is refused before the parser", "[config][limits]") {
  // toml++ 3.3.0 asserts (in a debug build) that an array element does not start
  // with '}'; found by the config fuzz target (a bit flipped in the example config).
  CheckRefused("s=[}", 1, {"an array element is missing before this '}'"});
  CheckRefused("[camera]\nuri = [1, }\n", 2, {"array element is missing"});
  CheckRefused("a = [ # note\n  }\n", 2, {"array element is missing"});
  CheckRefused("a = [[1], [\t}]]\n", 1, {"array element is missing"});
  CheckRefused("a = {b = [}]}\n", 1, {"array element is missing"});
  // What the parser reports itself, and what is valid, passes the scan.
  CHECK_FALSE(Mentions(Parse("a = [1, ]\nb = [ ]\nc = [\n]\nd = [{x = 1}, {y = 2}]\n"), "not parsed"));
  CHECK(Mentions(Parse("a = {b = 1, }\n"), "t.toml:1: not valid TOML"));
  CHECK_FALSE(Mentions(Parse("a = \"[}\" # [}\nb = '[, }'\n"), "not parsed"));
}

TEST_CASE("Strings, literal strings and comments do not count as structure", "[config][limits]") {
  const std::string brackets = Repeat("[{", 20);
  const Parsed p = Parse("# " + brackets + "\n[camera]\nuri = \"depthcap-virtual://x?" + brackets +
                         "\\\"#\"\n[database]\npath = '/a" + brackets +
                         "'\n"
                         "runtime_dir = \"\"\"/r\\\"\"\"" +
                         brackets + "\"\"\"\"\n");
  INFO(p.Dump());
  REQUIRE(p.config.ok());
  CHECK(p.config->camera_uri == "depthcap-virtual://x?" + brackets + "\"#");
  CHECK(p.config->runtime_dir == "/r\"\"\"" + brackets + "\"");
  CHECK(ParseDaemonConfig(ExampleConfigText(), "depthcap.toml", nullptr).ok());
}

TEST_CASE("String values are bounded per key", "[config][limits]") {
  const std::string uri255 = "depthcap-virtual://synthetic?x=" + std::string(255 - 31, 'a');
  REQUIRE(uri255.size() == 255);
  CHECK(Parse("[camera]\nuri = \"" + uri255 + "\"\n").config.ok());
  const Parsed p = Parse("[camera]\nuri = \"" + uri255 + "b\"\n");
  CHECK(Mentions(p, "t.toml:2: camera.uri must be at most 255 bytes long, not 256"));
  CHECK(Mentions(Parse("[[target]]\nhost = \"" + std::string(254, 'h') + "\"\n"),
                 "target.0.host must be at most 253 bytes long, not 254"));
  CHECK(Mentions(Parse("[[target]]\nname = \"" + std::string(65, 'n') + "\"\n"),
                 "target.0.name must be at most 64 bytes long"));
  CHECK(Mentions(Parse("[database]\npath = \"/" + std::string(4095, 'p') + "\"\n"),
                 "database.path must be at most 4095 bytes long, not 4096"));
  // Overrides go through the same bounds; a 20 MB value is refused, briefly.
  DaemonConfig c;
  const Status s = ApplyOverride(&c, "camera.uri=" + std::string(20 << 20, 'u'));
  CHECK(s.message() == "override 'camera.uri=" + std::string(85, 'u') +
                           "...': camera.uri must be at most 255 bytes long, not 20971520");
  CHECK(c.camera_uri.empty());
  const Status units = ApplyOverride(&c, "target.0.units=" + std::string(1000, 'm'));
  CHECK(units.message().find("not '" + std::string(64, 'm') + "...' (1000 bytes)") != std::string::npos);
}
