#include "tests/platform/kinect/fakenect_child.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace depthcap::testing {
namespace {

constexpr int kChildLimitS = 300;

std::string ReadAll(int fd) {
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<size_t>(n));
  return text;
}

}  // namespace

std::string ChildReport::Get(const std::string& key) const {
  const auto it = values.find(key);
  return it == values.end() ? "" : it->second;
}

long ChildReport::Number(const std::string& key) const {
  const std::string v = Get(key);
  return v.empty() ? -1 : std::strtol(v.c_str(), nullptr, 10);
}

std::string ChildReport::Text() const {
  std::string text = "child exit " + std::to_string(exit_code) + ", signal " + std::to_string(term_signal) + "\n";
  for (const auto& [key, value] : values) text += key + " " + value + "\n";
  return text;
}

ChildReport RunInChild(const std::string& dump, const std::function<void(const Reporter&)>& body) {
  int fds[2];
  ChildReport report;
  if (pipe(fds) != 0) return report;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    if (dump.empty()) {
      unsetenv("FAKENECT_PATH");
    } else {
      setenv("FAKENECT_PATH", dump.c_str(), 1);
    }
    FILE* out = fdopen(fds[1], "w");
    body([out](const std::string& key, const std::string& value) {
      std::fprintf(out, "%s %s\n", key.c_str(), value.c_str());
    });
    std::fclose(out);
    std::fflush(nullptr);
    _exit(0);
  }
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    return report;
  }
  std::thread killer([pid] {
    for (int i = 0; i < kChildLimitS * 10; ++i) {
      siginfo_t info{};
      if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid != 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    kill(pid, SIGKILL);
  });
  const std::string text = ReadAll(fds[0]);
  close(fds[0]);
  killer.join();
  int status = 0;
  waitpid(pid, &status, 0);
  report.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  report.term_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const size_t space = line.find(' ');
    if (space != std::string::npos) report.values[line.substr(0, space)] = line.substr(space + 1);
  }
  return report;
}

}  // namespace depthcap::testing
