// Limits on a config file's text, checked before the TOML parser sees it: toml++
// recurses once per nesting level (a key of 150000 dotted parts overflows the stack),
// keeps the whole document in memory (a file of 10^6 tables takes hundreds of MB) and
// has undefined behaviour on some non-ASCII characters outside strings, and asserts
// (or assumes, in some release builds) that a table header starts with its name and
// that an array element is not a '}'. A daemon config needs none of these, so a file
// that goes beyond them is refused unparsed.
//
// Internal to lib/config (parse.cc, override.cc); the limits are documented in docs/service.md.
// Thread-safety: pure functions.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "lib/config/daemon_config.h"
#include "lib/core/status.h"

namespace depthcap::config_internal {

inline constexpr size_t kMaxConfigBytes = 64 * 1024;  // the whole file
inline constexpr size_t kMaxLineBytes = 8192;         // one line, without its line break
inline constexpr size_t kMaxKeyBytes = 64;            // one key as written, dots and quotes included
inline constexpr size_t kMaxNesting = 8;              // dotted key parts + tables + arrays + inline tables
inline constexpr size_t kMaxEntries = 2048;           // key/value pairs + table headers + array elements

// The first limit `text` goes beyond, as a diagnostic of `file_name` with its line;
// nullopt when the text may be given to the parser. Also refused: text that is not
// valid UTF-8 (overlong forms, surrogates and code points above U+10FFFF included),
// and non-ASCII characters outside quoted strings and comments (bare keys are ASCII:
// A-Z a-z 0-9 _ -). A UTF-8 byte order mark at the start is allowed.
std::optional<ConfigDiagnostic> CheckTextLimits(std::string_view text, const std::string& file_name);

// The first byte of `text` that does not start a valid UTF-8 sequence (as
// CheckTextLimits judges it), said as CheckTextLimits says it: "is not valid UTF-8
// (byte 0xXX at column N)", N counted from 1 over all of `text`; nullopt when all of
// `text` is valid.
std::optional<std::string> FirstUtf8Problem(std::string_view text);

// The text of `path`, reading at most kMaxConfigBytes + 1 bytes (so a huge file or
// a device is not read whole). Only a regular file is read: a FIFO, a device, a socket
// or a folder is IOError ("is not a regular file (a FIFO)..."), found without
// blocking (the file is opened O_NONBLOCK and judged by fstat of what was opened).
// NotFound when it does not exist, IOError when it cannot be read; each message
// starts with the path.
Result<std::string> ReadConfigText(const std::string& path);

}  // namespace depthcap::config_internal
