// The config text's limits, checked in two passes: the encoding and line lengths,
// then a light scan of TOML's structure (keys, tables, arrays, strings, comments)
// that measures nesting and counts entries without building anything.
#include "lib/config/text_limits.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

namespace depthcap::config_internal {
namespace {

struct Found {
  size_t offset;  // the byte the problem is at
  std::string message;
};

std::string Hex(unsigned value, int digits) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%0*X", digits, value);
  return buffer;
}

// "is not valid UTF-8 (byte 0xXX at column N)", the problem both a file and an
// override are refused with.
std::string NotUtf8(unsigned char byte, size_t column) {
  return "is not valid UTF-8 (byte 0x" + Hex(byte, 2) + " at column " + std::to_string(column) + ")";
}

// The length of the valid UTF-8 sequence at text[i] (1..4) and its code point, or 0
// when the bytes there are not one (a stray continuation byte, a truncated sequence,
// an overlong form, a surrogate, a code point above U+10FFFF).
size_t Utf8Sequence(std::string_view text, size_t i, char32_t* code_point) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned lead = byte(i);
  size_t length = 0;
  char32_t cp = 0;
  if (lead < 0x80) {
    length = 1, cp = lead;
  } else if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, cp = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, cp = lead & 0x0F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, cp = lead & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  const bool overlong = (length == 3 && cp < 0x800) || (length == 4 && cp < 0x10000);
  if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return 0;
  *code_point = cp;
  return length;
}

std::optional<Found> CheckEncodingAndLines(std::string_view text, size_t start) {
  size_t line_start = 0;
  const auto line_too_long = [&](size_t end) -> std::optional<Found> {
    if (end > line_start && text[end - 1] == '\r') --end;
    if (end - line_start <= kMaxLineBytes) return std::nullopt;
    return Found{line_start, "this line is " + std::to_string(end - line_start) + " bytes long; the limit is " +
                                 std::to_string(kMaxLineBytes) + " bytes per line"};
  };
  for (size_t i = start; i < text.size();) {
    if (text[i] == '\n') {
      if (auto found = line_too_long(i)) return found;
      line_start = ++i;
      continue;
    }
    char32_t cp = 0;
    const size_t length = Utf8Sequence(text, i, &cp);
    if (length == 0) {
      return Found{i,
                   NotUtf8(static_cast<unsigned char>(text[i]), i - line_start + 1) + ": a config must be UTF-8 text"};
    }
    i += length;
  }
  return line_too_long(text.size());
}

bool IsBareKeyChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

// One pass over valid UTF-8 text. Contexts: a key (at a line's start at the top
// level, in a [table] header, after '{' or ',' in an inline table), a value (after
// '=', in an array), or after a value or a header (until the next line or separator).
class StructureScan {
 public:
  StructureScan(std::string_view text, size_t start) : text_(text), i_(start) {}

  std::optional<Found> Run() {
    while (i_ < text_.size() && !found_) {
      const char c = text_[i_];
      if (c == '\n') {
        NewLine();
      } else if (c == ' ' || c == '\t' || c == '\r') {
        in_bare_part_ = false;
        in_bare_value_ = false;
        ++i_;
      } else if (c == '#') {
        while (i_ < text_.size() && text_[i_] != '\n') ++i_;
      } else if ((c == '"' || c == '\'') && !MidToken()) {
        String(c);
      } else if (context_ == Context::kKey) {
        KeyChar(c);
      } else {
        ValueChar(c);
      }
    }
    return std::move(found_);
  }

 private:
  enum class Context { kKey, kValue, kAfter };

  void Fail(size_t offset, std::string message) {
    if (!found_) found_ = Found{offset, std::move(message)};
  }

  // A quote right after a bare key's or a bare value's character ("0\"...", "a'b")
  // starts no string: toml++ reads on to the next terminator as part of the bare
  // token, so what follows is outside a string, non-ASCII characters included.
  bool MidToken() const {
    return (context_ == Context::kKey && in_bare_part_) || (context_ == Context::kValue && in_bare_value_);
  }

  // The nesting of the innermost open array or inline table; at the top level, that
  // of the last [table] header (a key below [a.b] sits at depth 2 + its parts).
  size_t Depth() const { return containers_.empty() ? header_parts_ : containers_.back(); }

  void StartKey() {
    context_ = Context::kKey;
    key_parts_ = 0;
    key_bytes_ = 0;
    in_bare_part_ = false;
  }

  void CountEntry() {
    if (++entries_ > kMaxEntries) {
      Fail(i_, "the file holds more than " + std::to_string(kMaxEntries) +
                   " entries (key/value pairs, tables and array elements together)");
    }
  }

  void AddKeyBytes(size_t n) {
    key_bytes_ += n;
    if (key_bytes_ > kMaxKeyBytes) {
      Fail(i_, "a key is longer than " + std::to_string(kMaxKeyBytes) + " bytes");
    }
  }

  void AddKeyPart() {
    ++key_parts_;
    if ((in_header_ ? 0 : Depth()) + key_parts_ > kMaxNesting) {
      Fail(i_, "a key nests deeper than " + std::to_string(kMaxNesting) +
                   " levels (its dotted parts, its table, arrays and inline tables together)");
    }
  }

  void NewLine() {
    ++i_;
    in_bare_value_ = false;
    if (!containers_.empty()) return;
    in_header_ = false;
    StartKey();
  }

  void KeyChar(char c) {
    if (c == '[' && containers_.empty() && key_parts_ == 0 && !in_header_) {  // [table] or [[table]]
      in_header_ = true;
      StartKey();
      CountEntry();
      const bool array_of_tables = i_ + 1 < text_.size() && text_[i_ + 1] == '[';
      i_ += array_of_tables ? 2 : 1;
      HeaderStartsWithKey(array_of_tables);
      return;
    }
    if (c == ']' && in_header_) {
      in_header_ = false;
      header_parts_ = key_parts_;
      context_ = Context::kAfter;
      i_ += (i_ + 1 < text_.size() && text_[i_ + 1] == ']') ? 2 : 1;
      return;
    }
    if (IsBareKeyChar(c)) {
      if (!in_bare_part_) AddKeyPart();
      in_bare_part_ = true;
      AddKeyBytes(1);
      ++i_;
    } else if (c == '.') {
      in_bare_part_ = false;
      AddKeyBytes(1);
      ++i_;
    } else if (c == '=' && !in_header_) {
      CountEntry();
      value_key_parts_ = key_parts_;
      context_ = Context::kValue;
      in_bare_value_ = false;
      ++i_;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      Fail(i_, "a bare key holds the non-ASCII character " + CodePointAt(i_) +
                   ": bare keys may hold only A-Z a-z 0-9 _ and -");
    } else {
      ValueChar(c);  // brackets and commas of inline tables; anything else the parser reports
    }
  }

  // toml++ reads a header's key without checking its first character (a debug
  // assertion, an assumption in some release builds): "[[# note" must stop here.
  // "[ [" and "[ ]" it reports itself.
  void HeaderStartsWithKey(bool array_of_tables) {
    size_t j = i_;
    while (j < text_.size() && (text_[j] == ' ' || text_[j] == '\t')) ++j;
    const char c = j < text_.size() ? text_[j] : '\n';
    const bool reported = c == ']' || (c == '[' && !array_of_tables);
    if (!IsBareKeyChar(c) && c != '"' && c != '\'' && !reported) {
      Fail(j, "a [table] header must start with its name (A-Z a-z 0-9 _ - or a quoted name)");
    }
  }

  void ValueChar(char c) {
    in_bare_value_ = false;
    // toml++ reads an array element without checking it is not a '}' (a debug
    // assertion, an assumption in some release builds): "[}" and "[1, }" stop here.
    if (c == '}' && awaiting_element_) {
      Fail(i_, "an array element is missing before this '}' (right after '[' or ','): an array ends with ']'");
      return;
    }
    awaiting_element_ = false;
    if (c == '[' || c == '{') {
      const size_t depth = Depth() + value_key_parts_ + 1;
      if (depth > kMaxNesting) {
        Fail(i_, "a value nests deeper than " + std::to_string(kMaxNesting) +
                     " levels (its key's dotted parts, its table, arrays and inline tables together)");
        return;
      }
      containers_.push_back(depth);
      kinds_.push_back(c);
      value_key_parts_ = 0;
      ++i_;
      awaiting_element_ = c == '[';
      if (c == '{')
        StartKey();
      else
        context_ = Context::kValue;
    } else if (c == ']' || c == '}') {
      if (!containers_.empty()) containers_.pop_back(), kinds_.pop_back();
      value_key_parts_ = 0;
      context_ = Context::kAfter;
      ++i_;
    } else if (c == ',') {
      const bool in_table = !kinds_.empty() && kinds_.back() == '{';
      if (!kinds_.empty() && !in_table) CountEntry();
      ++i_;
      awaiting_element_ = !kinds_.empty() && !in_table;
      if (in_table)
        StartKey();
      else
        context_ = Context::kValue;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      Fail(i_, "the non-ASCII character " + CodePointAt(i_) +
                   " is outside a quoted string (only strings and comments may hold one)");
    } else {
      in_bare_value_ = context_ == Context::kValue;
      ++i_;
    }
  }

  // A basic ("...", """...""") or literal ('...', '''...''') string, up to its end.
  void String(char quote) {
    const std::string triple(3, quote);
    const bool multi_line = text_.substr(i_, 3) == triple;
    size_t j = i_ + (multi_line ? 3 : 1);
    while (j < text_.size()) {
      const char c = text_[j];
      if (c == '\\' && quote == '"') {
        j += 2;
      } else if (multi_line && text_.substr(j, 3) == triple) {
        j += 3;
        for (int extra = 0; extra < 2 && j < text_.size() && text_[j] == quote; ++extra) ++j;
        break;
      } else if (!multi_line && c == quote) {
        ++j;
        break;
      } else if (!multi_line && c == '\n') {
        break;  // unterminated: the parser reports it
      } else {
        ++j;
      }
    }
    j = std::min(j, text_.size());
    awaiting_element_ = false;
    if (context_ == Context::kKey) {
      in_bare_part_ = false;
      AddKeyPart();
      AddKeyBytes(j - i_);
    } else {
      context_ = Context::kAfter;
    }
    i_ = j;
  }

  std::string CodePointAt(size_t i) const {
    char32_t cp = 0;
    Utf8Sequence(text_, i, &cp);
    return "U+" + Hex(static_cast<unsigned>(cp), 4);
  }

  std::string_view text_;
  size_t i_;
  std::optional<Found> found_;
  Context context_ = Context::kKey;
  std::vector<size_t> containers_;  // the nesting depth of each open array / inline table
  std::vector<char> kinds_;         // '[' or '{', parallel to containers_
  bool in_header_ = false;
  bool in_bare_part_ = false;
  bool in_bare_value_ = false;     // the last character was part of a bare value (1, true, 1979-05-27)
  bool awaiting_element_ = false;  // after an array's '[' or ',', blanks and comments (its next element)
  size_t header_parts_ = 0;        // the last [table] header's dotted parts
  size_t key_parts_ = 0;           // of the key being read
  size_t key_bytes_ = 0;
  size_t value_key_parts_ = 0;  // the parts of the key whose value is being read
  size_t entries_ = 0;
};

ConfigDiagnostic AtOffset(std::string_view text, const std::string& file_name, const Found& found) {
  ConfigDiagnostic d;
  d.file = file_name;
  d.line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < found.offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++d.line, line_start = i + 1;
  }
  d.column = static_cast<int>(found.offset - line_start + 1);
  d.message = found.message + " (the file was not parsed)";
  return d;
}

}  // namespace

std::optional<std::string> FirstUtf8Problem(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    char32_t cp = 0;
    const size_t length = Utf8Sequence(text, i, &cp);
    if (length == 0) return NotUtf8(static_cast<unsigned char>(text[i]), i + 1);
    i += length;
  }
  return std::nullopt;
}

std::optional<ConfigDiagnostic> CheckTextLimits(std::string_view text, const std::string& file_name) {
  if (text.size() > kMaxConfigBytes) {
    return ConfigDiagnostic{file_name, 0, 0,
                            "is " + std::to_string(text.size()) + " bytes or more; a config may be at most " +
                                std::to_string(kMaxConfigBytes) + " bytes (the file was not parsed)"};
  }
  const size_t start = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a byte order mark
  std::optional<Found> found = CheckEncodingAndLines(text, start);
  if (!found) found = StructureScan(text, start).Run();
  if (!found) return std::nullopt;
  return AtOffset(text, file_name, *found);
}

namespace {

// What the file at `st` is, for "is not a regular file (a FIFO)".
const char* FileKind(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a plain file";
}

// Up to kMaxConfigBytes + 1 bytes of the open regular file `fd`.
Result<std::string> ReadAtMostLimit(int fd, const std::string& path) {
  std::string text(kMaxConfigBytes + 1, '\0');
  size_t n = 0;
  while (n < text.size()) {
    const ssize_t got = ::read(fd, text.data() + n, text.size() - n);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return Status::IOError(path + ": read failed: " + std::strerror(errno));
    if (got == 0) break;
    n += static_cast<size_t>(got);
  }
  text.resize(n);
  return text;
}

}  // namespace

Result<std::string> ReadConfigText(const std::string& path) {
  // O_NONBLOCK: opening a FIFO (or a device) must not wait for a writer; what was
  // opened is then judged by fstat, so nothing can be swapped in between.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT) return Status::NotFound(path + ": no such file");
    if (err == EISDIR) return Status::IOError(path + ": is a folder, not a file");
    return Status::IOError(path + ": cannot open: " + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return Status::IOError(path + ": cannot stat: " + std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    if (S_ISDIR(st.st_mode)) return Status::IOError(path + ": is a folder, not a file");
    return Status::IOError(path + ": is not a regular file (" + FileKind(st) +
                           "): a config must be a plain file, read whole");
  }
  Result<std::string> text = ReadAtMostLimit(fd, path);
  ::close(fd);
  return text;
}

}  // namespace depthcap::config_internal
