#include "platform/systemd/signals.h"

#include <errno.h>
#include <poll.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cstring>
#include <string>

namespace depthcap {

Result<std::unique_ptr<SignalSet>> SignalSet::Create(std::initializer_list<int> signals) {
  sigset_t set;
  sigemptyset(&set);
  for (int signo : signals) sigaddset(&set, signo);
  if (const int r = pthread_sigmask(SIG_BLOCK, &set, nullptr); r != 0) {
    return Status::IOError(std::string("blocking signals: ") + std::strerror(r));
  }
  const int fd = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd < 0) return Status::IOError(std::string("signalfd: ") + std::strerror(errno));
  return std::unique_ptr<SignalSet>(new SignalSet(fd));
}

SignalSet::~SignalSet() { close(fd_); }

std::optional<int> SignalSet::Wait(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, timeout_ms);
  if (ready <= 0) return std::nullopt;  // time-out, or EINTR
  signalfd_siginfo info{};
  const ssize_t n = read(fd_, &info, sizeof(info));
  if (n != static_cast<ssize_t>(sizeof(info))) return std::nullopt;  // taken by another reader
  return static_cast<int>(info.ssi_signo);
}

void IgnoreBrokenPipe() { signal(SIGPIPE, SIG_IGN); }

std::string SignalName(int signo) {
  switch (signo) {
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGQUIT: return "SIGQUIT";
    case SIGUSR1: return "SIGUSR1";
    case SIGUSR2: return "SIGUSR2";
    case SIGPIPE: return "SIGPIPE";
  }
  return "signal " + std::to_string(signo);
}

}  // namespace depthcap
