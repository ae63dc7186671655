// TODO(merge): the stand-in wiring until lib/config, lib/osc, platform/net and
// platform/systemd land; replaced by wiring.cc then. Minimal on purpose.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include <systemd/sd-daemon.h>

#include "app/depthcapd/wiring.h"

namespace depthcap::daemon {
namespace {

class Writer {
 public:
  void Str(const std::string& s) {
    b_.insert(b_.end(), s.begin(), s.end());
    do b_.push_back(0); while (b_.size() % 4);
  }
  void I32(int32_t v) {
    uint32_t u = static_cast<uint32_t>(v);
    for (int s = 24; s >= 0; s -= 8) b_.push_back(static_cast<uint8_t>(u >> s));
  }
  void F32(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    I32(static_cast<int32_t>(u));
  }
  std::vector<uint8_t> b_;
};

std::vector<uint8_t> Message(const std::string& address, const std::string& tags,
                             const std::function<void(Writer&)>& args) {
  Writer w;
  w.Str(address);
  w.Str("," + tags);
  args(w);
  return w.b_;
}

class InterimTarget : public OutputTarget {
 public:
  InterimTarget(TargetSettings t, int fd, sockaddr_in to) : t_(std::move(t)), fd_(fd), to_(to) {}
  ~InterimTarget() override { ::close(fd_); }
  std::string name() const override { return t_.name; }
  Status SendFrame(const PipelineOutput& f) override {
    Writer b;
    b.Str("#bundle");
    b.I32(0);
    b.I32(1);
    auto add = [&](const std::vector<uint8_t>& m) {
      b.I32(static_cast<int32_t>(m.size()));
      b.b_.insert(b.b_.end(), m.begin(), m.end());
    };
    add(Message("/depthcap/frame", "iis", [&](Writer& w) {
      w.I32(static_cast<int32_t>(f.frame_number));
      w.I32(kUserId);
      w.Str(f.motion_name);
    }));
    for (size_t j = 0; j < kJointCount; ++j) {
      const JointState& s = f.skeleton.joints[j];
      add(Message("/depthcap/joint", "sifff", [&](Writer& w) {
        w.Str(std::string(JointName(static_cast<Joint>(j))));
        w.I32(kUserId);
        w.F32(s.position.x);
        w.F32(s.position.y);
        w.F32(s.position.z);
      }));
    }
    return Send(b.b_);
  }
  Status SendEvent(int user, PresenceChange c) override {
    return Send(Message(c == PresenceChange::kEntered ? "/depthcap/new_user" : "/depthcap/lost_user", "i",
                        [&](Writer& w) { w.I32(user); }));
  }
  Status SendStatus(const StatusReport& r) override {
    return Send(Message("/depthcap/status", "ssi", [&](Writer& w) {
      w.Str(r.camera_state);
      w.Str(r.database_identity);
      w.I32(static_cast<int32_t>(r.frames));
    }));
  }

 private:
  Status Send(const std::vector<uint8_t>& d) {
    if (::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_) < 0) {
      return Status::IOError(t_.name + ": " + std::strerror(errno));
    }
    return Status::Ok();
  }
  TargetSettings t_;
  int fd_;
  sockaddr_in to_;
};

class InterimManager : public ServiceManager {
 public:
  void Ready() override { sd_notify(0, "READY=1"); }
  void Status(const std::string& text) override { sd_notify(0, ("STATUS=" + text).c_str()); }
  void Watchdog() override { sd_notify(0, "WATCHDOG=1"); }
  void Stopping() override { sd_notify(0, "STOPPING=1"); }
  void Reloading() override { sd_notify(0, "RELOADING=1"); }
  std::chrono::microseconds WatchdogInterval() const override {
    uint64_t usec = 0;
    return sd_watchdog_enabled(0, &usec) > 0 ? std::chrono::microseconds(usec) : std::chrono::microseconds(0);
  }
};

}  // namespace

Result<ServiceSettings> LoadSettings(const CommandLine& line) {
  std::error_code ec;
  if (line.config_given || std::filesystem::exists(line.config_path, ec)) {
    return Status::NotSupported(line.config_path + ": config files are not read yet (interim wiring)");
  }
  if (!line.overrides.empty()) return Status::NotSupported("--set: not handled yet (interim wiring)");
  return ServiceSettings{};
}

int CheckConfig(const std::string& path) {
  std::fprintf(stderr, "%s: config checking is not available yet (interim wiring)\n", path.c_str());
  return 1;
}

Result<std::vector<std::unique_ptr<OutputTarget>>> MakeTargets(const std::vector<TargetSettings>& targets) {
  std::vector<std::unique_ptr<OutputTarget>> out;
  for (const TargetSettings& t : targets) {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(t.port);
    if (::inet_pton(AF_INET, t.host.c_str(), &to.sin_addr) != 1) return Status::InvalidArgument(t.host + ": not an IPv4 address");
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return Status::IOError(std::string("socket: ") + std::strerror(errno));
    out.push_back(std::make_unique<InterimTarget>(t, fd, to));
  }
  return out;
}

std::unique_ptr<ServiceManager> MakeServiceManager() { return std::make_unique<InterimManager>(); }

LogFn MakeLogger(const std::string&) {
  return [](LogPriority p, const std::string& text) {
    std::fprintf(stderr, "<%d>depthcapd: %s\n", static_cast<int>(p), text.c_str());
  };
}

struct SignalWatcher::Impl {
  int fd = -1;
  std::atomic<bool> done{false};
  std::thread thread;
};

SignalWatcher::SignalWatcher() : impl_(std::make_unique<Impl>()) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGHUP);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  impl_->fd = signalfd(-1, &set, SFD_CLOEXEC);
}

SignalWatcher::~SignalWatcher() {
  impl_->done = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  if (impl_->fd >= 0) ::close(impl_->fd);
}

void SignalWatcher::Watch(std::function<void()> on_stop, std::function<void()> on_reload) {
  impl_->thread = std::thread([this, on_stop, on_reload] {
    while (!impl_->done) {
      pollfd p{impl_->fd, POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      signalfd_siginfo info;
      if (::read(impl_->fd, &info, sizeof info) != sizeof info) continue;
      if (info.ssi_signo == SIGHUP) on_reload();
      else on_stop();
    }
  });
}

}  // namespace depthcap::daemon
