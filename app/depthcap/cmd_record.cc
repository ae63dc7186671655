// depthcap record URI OUT.oni (--frames N | --seconds S): a real .oni through
// openni::Recorder, checked by playing it back. SIGINT and SIGTERM stop a recording:
// the temporary file is removed, an existing OUT.oni stays as it was, exit 128 + signal.
#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "platform/openni/recorder.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

// SIGINT and SIGTERM are blocked in every thread while a recording runs (OpenNI2's
// threads, started later, inherit the mask), so no system call anywhere is
// interrupted by them; the recording polls for a pending one instead.
class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &old_mask_);
  }
  ~StopSignals() { pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr); }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // True once SIGINT or SIGTERM was sent to the process (taken from its pending set).
  bool Requested() {
    if (signal_ == 0) {
      const timespec now{0, 0};
      const int taken = sigtimedwait(&set_, nullptr, &now);
      if (taken > 0) signal_ = taken;
    }
    return signal_ != 0;
  }
  int signal() const { return signal_; }

 private:
  sigset_t set_{};
  sigset_t old_mask_{};
  int signal_ = 0;
};

void PrintUsage() {
  std::printf(
      "usage: depthcap record URI OUT.oni (--frames N | --seconds S) [--timeout-ms MS]\n\n"
      "URI: \"\" for the first device, a device URI from 'depthcap devices', an .oni file,\n"
      "or a virtual camera (depthcap-virtual://...). The file is played back afterwards\n"
      "and the command fails if it lacks any frame the camera delivered. OUT.oni is\n"
      "replaced only by a complete recording: after a failure an existing OUT.oni is\n"
      "unchanged. OUT.oni must not be a directory. Ctrl-C (SIGINT) or SIGTERM stops the\n"
      "recording: nothing is written, an existing OUT.oni is left as it was, and the\n"
      "exit status is 130 (SIGINT) or 143 (SIGTERM).\n");
}

int RunRecord(const std::vector<std::string>& args) {
  ArgParser p("record", args);
  if (p.HelpRequested()) {
    PrintUsage();
    return 0;
  }
  RecordRequest request;
  request.frames = static_cast<int>(p.IntOption("--frames", 0));
  request.seconds = p.DoubleOption("--seconds", 0);
  request.timeout_ms = static_cast<int>(p.IntOption("--timeout-ms", 3000));
  if ((request.frames > 0) == (request.seconds > 0)) p.Error("give exactly one of --frames N or --seconds S (> 0)");
  const std::vector<std::string> pos = p.Positionals();
  if (!p.Finish(2, 2)) return 2;
  request.uri = pos[0];
  request.output_path = pos[1];
  std::unique_ptr<Progress> bar;  // made at the first frame, when the total is known
  StopSignals stop_signals;
  request.stop_requested = [&] { return stop_signals.Requested(); };
  Result<RecordReport> report = RecordOni(request, [&](int done, int total) {
    if (!bar) bar = std::make_unique<Progress>("record", static_cast<size_t>(total));
    bar->Update(static_cast<size_t>(done), "frames");
  });
  if (bar) bar->Finish();
  if (!report.ok() && stop_signals.signal() != 0) {
    std::error_code ec;
    const bool kept = std::filesystem::exists(request.output_path, ec);
    std::fprintf(stderr, "depthcap record: interrupted (%s); %s %s\n",
                 stop_signals.signal() == SIGINT ? "SIGINT" : "SIGTERM", request.output_path.c_str(),
                 kept ? "left as it was" : "not written");
    return 128 + stop_signals.signal();
  }
  if (!report.ok()) {
    std::fprintf(stderr, "depthcap record: %s\n", report.status().ToString().c_str());
    if (report.status().code() != StatusCode::kInvalidArgument) {
      std::fprintf(stderr, "depthcap record: %s was not written (a file there is as it was)\n",
                   request.output_path.c_str());
    }
    return 1;
  }
  std::printf("%s: %d frames %dx%d at %.0f fps (requested %d), all %d delivered frames in the file\n",
              request.output_path.c_str(), report->frames_in_file, report->width, report->height, report->fps,
              report->frames_requested, report->frames_delivered);
  return 0;
}

const CommandRegistration kRecord{"record", "URI OUT.oni (--frames N | --seconds S)",
                                  "record any OpenNI2 source into an .oni file, no frame lost", RunRecord, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
