#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "platform/systemd/log.h"
#include "tests/platform/systemd/temp_dir.h"

using namespace depthcap;

namespace {

// A file that stands in for stderr or the journal stream.
class SinkFile {
 public:
  SinkFile() : path_(dir_.path() + "/sink") {
    fd_ = open(path_.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_APPEND | O_CLOEXEC, 0600);
    REQUIRE(fd_ >= 0);
  }
  ~SinkFile() { close(fd_); }
  int fd() const { return fd_; }
  std::string Text() const {
    std::ifstream in(path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // JOURNAL_STREAM's value for this file: "device:inode".
  std::string DeviceInode() const {
    struct stat st {};
    REQUIRE(fstat(fd_, &st) == 0);
    return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }

 private:
  testing::TempDir dir_;
  std::string path_;
  int fd_ = -1;
};

}  // namespace

TEST_CASE("Journal lines carry the syslog priority prefix", "[systemd]") {
  SinkFile sink;
  Logger log(sink.fd(), /*journal=*/true, "depthcapd");
  log.SetLevel(LogLevel::kDebug);
  log.Error("camera lost");
  log.Warning("target studio: host unreachable");
  log.Notice("database reloaded");
  log.Info("30 fps");
  log.Debug("window full");
  CHECK(sink.Text() ==
        "<3>camera lost\n<4>target studio: host unreachable\n<5>database reloaded\n<6>30 fps\n"
        "<7>window full\n");
}

TEST_CASE("Terminal lines name the program and the level", "[systemd]") {
  SinkFile sink;
  Logger log(sink.fd(), /*journal=*/false, "depthcapd");
  log.Error("camera lost");
  log.Info("30 fps");
  CHECK(sink.Text() == "depthcapd: error: camera lost\ndepthcapd: info: 30 fps\n");
}

TEST_CASE("Every line of a message gets the prefix", "[systemd]") {
  Logger journal(-1, true, "depthcapd");
  CHECK(journal.Format(LogLevel::kError, "a.toml:2: bad\na.toml:5: worse") == "<3>a.toml:2: bad\n<3>a.toml:5: worse\n");
  CHECK(journal.Format(LogLevel::kInfo, "ends with newline\n") == "<6>ends with newline\n");
  CHECK(journal.Format(LogLevel::kInfo, "") == "<6>\n");
  Logger terminal(-1, false, "depthcapd");
  CHECK(terminal.Format(LogLevel::kWarning, "one\ntwo") == "depthcapd: warning: one\ndepthcapd: warning: two\n");
}

TEST_CASE("The level filter drops less important messages", "[systemd]") {
  SinkFile sink;
  Logger log(sink.fd(), true, "depthcapd");
  CHECK(log.level() == LogLevel::kInfo);
  log.Debug("dropped");
  log.Info("kept");
  log.SetLevel(LogLevel::kWarning);
  log.Notice("dropped");
  log.Warning("kept");
  log.Error("kept");
  CHECK(sink.Text() == "<6>kept\n<4>kept\n<3>kept\n");
  CHECK(log.Enabled(LogLevel::kError));
  CHECK_FALSE(log.Enabled(LogLevel::kInfo));
}

TEST_CASE("Log level names are the config's values", "[systemd]") {
  for (const char* name : {"error", "warning", "notice", "info", "debug"}) {
    LogLevel level{};
    REQUIRE(LogLevelFromName(name, &level));
    CHECK(std::string(LogLevelName(level)) == name);
  }
  LogLevel level = LogLevel::kInfo;
  CHECK_FALSE(LogLevelFromName("warn", &level));
  CHECK(level == LogLevel::kInfo);
}

TEST_CASE("JOURNAL_STREAM is matched against the stream's device and inode", "[systemd]") {
  SinkFile sink;
  SinkFile other;
  CHECK(IsJournalStream(sink.fd(), sink.DeviceInode().c_str()));
  CHECK_FALSE(IsJournalStream(sink.fd(), other.DeviceInode().c_str()));
  CHECK_FALSE(IsJournalStream(sink.fd(), nullptr));
  CHECK_FALSE(IsJournalStream(sink.fd(), ""));
  CHECK_FALSE(IsJournalStream(sink.fd(), "12"));
  CHECK_FALSE(IsJournalStream(sink.fd(), (sink.DeviceInode() + "x").c_str()));
  CHECK_FALSE(IsJournalStream(-1, sink.DeviceInode().c_str()));
}

TEST_CASE("A stderr Logger uses prefixes only when JOURNAL_STREAM names stderr", "[systemd]") {
  SinkFile sink;
  const int saved = dup(STDERR_FILENO);
  REQUIRE(saved >= 0);
  REQUIRE(dup2(sink.fd(), STDERR_FILENO) == STDERR_FILENO);
  setenv("JOURNAL_STREAM", sink.DeviceInode().c_str(), 1);
  bool journal_when_matching = false;
  {
    Logger log("depthcapd");
    journal_when_matching = log.journal();
    log.Error("to the journal");
  }
  setenv("JOURNAL_STREAM", "1:1", 1);
  bool journal_when_not = true;
  {
    Logger log("depthcapd");
    journal_when_not = log.journal();
    log.Error("to a terminal");
  }
  unsetenv("JOURNAL_STREAM");
  dup2(saved, STDERR_FILENO);
  close(saved);
  CHECK(journal_when_matching);
  CHECK_FALSE(journal_when_not);
  CHECK(sink.Text() == "<3>to the journal\ndepthcapd: error: to a terminal\n");
}

TEST_CASE("Messages from several threads never interleave", "[systemd]") {
  SinkFile sink;
  Logger log(sink.fd(), false, "depthcapd");
  constexpr int kThreads = 4;
  constexpr int kLines = 300;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&log, t] {
      const std::string body(200, static_cast<char>('a' + t));
      for (int i = 0; i < kLines; ++i)
        log.Info("thread " + std::to_string(t) + " " + body + "\nsecond line " + std::to_string(t));
    });
  }
  for (std::thread& thread : threads) thread.join();
  std::istringstream lines(sink.Text());
  std::string line;
  int count = 0;
  int last_thread = -1;
  bool pairs_intact = true;
  while (std::getline(lines, line)) {
    ++count;
    if (count % 2 == 1) {
      const std::string head = "depthcapd: info: thread ";
      REQUIRE(line.rfind(head, 0) == 0);
      last_thread = line[head.size()] - '0';
      CHECK(line == head + std::to_string(last_thread) + " " + std::string(200, static_cast<char>('a' + last_thread)));
    } else if (line != "depthcapd: info: second line " + std::to_string(last_thread)) {
      pairs_intact = false;
    }
  }
  CHECK(count == 2 * kThreads * kLines);
  CHECK(pairs_intact);
}
