#include "platform/systemd/log.h"

#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>

namespace depthcap {
namespace {

constexpr LogLevel kLevels[] = {LogLevel::kError, LogLevel::kWarning, LogLevel::kNotice, LogLevel::kInfo,
                                LogLevel::kDebug};

}  // namespace

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kError: return "error";
    case LogLevel::kWarning: return "warning";
    case LogLevel::kNotice: return "notice";
    case LogLevel::kInfo: return "info";
    case LogLevel::kDebug: return "debug";
  }
  return "?";
}

bool LogLevelFromName(std::string_view name, LogLevel* out) {
  for (LogLevel level : kLevels) {
    if (name == LogLevelName(level)) {
      *out = level;
      return true;
    }
  }
  return false;
}

bool IsJournalStream(int fd, const char* journal_stream) {
  if (journal_stream == nullptr || *journal_stream == '\0') return false;
  uintmax_t device = 0;
  uintmax_t inode = 0;
  char extra = 0;
  if (std::sscanf(journal_stream, "%" SCNuMAX ":%" SCNuMAX "%c", &device, &inode, &extra) != 2) {
    return false;
  }
  struct stat st {};
  if (fstat(fd, &st) != 0) return false;
  return static_cast<uintmax_t>(st.st_dev) == device && static_cast<uintmax_t>(st.st_ino) == inode;
}

Logger::Logger(int fd, bool journal, std::string program) : fd_(fd), journal_(journal), program_(std::move(program)) {}

Logger::Logger(std::string program)
    : Logger(STDERR_FILENO, IsJournalStream(STDERR_FILENO, std::getenv("JOURNAL_STREAM")), std::move(program)) {}

std::string Logger::Format(LogLevel level, std::string_view message) const {
  std::string prefix;
  if (journal_) {
    prefix = "<" + std::to_string(static_cast<int>(level)) + ">";
  } else {
    prefix = program_ + ": " + LogLevelName(level) + ": ";
  }
  std::string text;
  size_t start = 0;
  do {
    size_t end = message.find('\n', start);
    if (end == std::string_view::npos) end = message.size();
    text += prefix;
    text += message.substr(start, end - start);
    text += '\n';
    start = end + 1;
  } while (start < message.size());
  return text;
}

void Logger::Log(LogLevel level, std::string_view message) {
  if (!Enabled(level)) return;
  const std::string text = Format(level, message);
  std::lock_guard<std::mutex> lock(write_mutex_);
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // nowhere left to report it
    done += static_cast<size_t>(n);
  }
}

}  // namespace depthcap
