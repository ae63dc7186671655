// Log lines for the daemon: journald priorities under systemd, plain on a terminal.
//
// When stderr is connected to the journal (systemd sets JOURNAL_STREAM to the
// "device:inode" of that stream), each line starts with its syslog priority, "<3>"
// for an error (sd-daemon.h's SD_ERR), which journald stores as the entry's
// priority (`journalctl -p warning`). Elsewhere lines read
// "depthcapd: error: camera lost". A message with several lines gets the prefix on
// every line.
//
// Thread-safety: Log() may be called from any thread; each message is one write(2)
// under a mutex, so lines of different threads never interleave. SetLevel() is
// atomic. The sink fd is not owned and must outlive the Logger.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <string_view>

namespace depthcap {

// The syslog priorities journald understands, most important first.
enum class LogLevel : int { kError = 3, kWarning = 4, kNotice = 5, kInfo = 6, kDebug = 7 };

// "error", "warning", "notice", "info", "debug" (the config's log.level values).
const char* LogLevelName(LogLevel level);
bool LogLevelFromName(std::string_view name, LogLevel* out);

// Whether `fd` is the stream that `journal_stream` ("dev:ino", the JOURNAL_STREAM
// value; null = not set) names.
bool IsJournalStream(int fd, const char* journal_stream);

class Logger {
 public:
  // Logs to `fd`; `journal` chooses "<N>" prefixes over "program: level: ".
  Logger(int fd, bool journal, std::string program);
  // Logs to stderr, with prefixes when stderr is the journal (JOURNAL_STREAM).
  explicit Logger(std::string program);

  Logger(const Logger&) = delete;
  Logger& operator=(const Logger&) = delete;

  // Messages less important than `level` are dropped (default kInfo).
  void SetLevel(LogLevel level) { level_.store(static_cast<int>(level)); }
  LogLevel level() const { return static_cast<LogLevel>(level_.load()); }
  bool Enabled(LogLevel level) const { return static_cast<int>(level) <= level_.load(); }
  bool journal() const { return journal_; }

  void Log(LogLevel level, std::string_view message);
  void Error(std::string_view message) { Log(LogLevel::kError, message); }
  void Warning(std::string_view message) { Log(LogLevel::kWarning, message); }
  void Notice(std::string_view message) { Log(LogLevel::kNotice, message); }
  void Info(std::string_view message) { Log(LogLevel::kInfo, message); }
  void Debug(std::string_view message) { Log(LogLevel::kDebug, message); }

  // The text Log() writes for one message (tests, and callers with a sink of their own).
  std::string Format(LogLevel level, std::string_view message) const;

 private:
  int fd_;
  bool journal_;
  std::string program_;
  std::atomic<int> level_{static_cast<int>(LogLevel::kInfo)};
  std::mutex write_mutex_;
};

}  // namespace depthcap
