#include "platform/openni/recorder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <OpenNI.h>

#include "platform/fs/atomic_file.h"
#include "platform/openni/frame_source.h"
#include "platform/openni/oni_status.h"
#include "platform/openni/runtime.h"

namespace depthcap {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kRecorderStartLimit = std::chrono::seconds(5);
constexpr auto kPoll = std::chrono::milliseconds(5);

// Frames the camera delivered, as the recorder saw them. OpenNI2 hands each frame to
// an attached Recorder synchronously, but raises new-frame listeners from a thread of
// its own through an auto-reset event: one call may stand for several frames, and
// the last call may come after the stream stopped (under qemu, counting calls, even
// after letting the listener catch up, gave "holds 16 frames, the camera delivered
// 10" in 8 runs of 14). So the count is the span of frame indices seen (the newest
// frame's index at each call), never less than the number of calls.
class FrameCounter : public openni::VideoStream::NewFrameListener {
 public:
  void onNewFrame(openni::VideoStream& stream) override {
    openni::VideoFrameRef frame;
    if (stream.readFrame(&frame) == openni::STATUS_OK) {
      const int index = frame.getFrameIndex();
      int unset = -1;
      first_.compare_exchange_strong(unset, index);
      last_.store(index);
    }
    calls_.fetch_add(1);
  }
  int count() const {
    const int first = first_.load(), last = last_.load();
    const int span = first >= 0 && last >= first ? last - first + 1 : 0;
    return std::max(span, calls_.load());
  }

 private:
  std::atomic<int> calls_{0};
  std::atomic<int> first_{-1}, last_{-1};
};

// After the stream stopped: lets the listener thread catch up with the last frames
// (until its count has not changed for kSettle, at most kSettleLimit).
constexpr auto kSettle = std::chrono::milliseconds(250);
constexpr auto kSettleLimit = std::chrono::seconds(2);
void WaitUntilSettled(const FrameCounter& counter) {
  const auto limit = Clock::now() + kSettleLimit;
  int seen = counter.count();
  auto quiet_since = Clock::now();
  while (Clock::now() - quiet_since < kSettle && Clock::now() < limit) {
    std::this_thread::sleep_for(kPoll);
    if (counter.count() != seen) seen = counter.count(), quiet_since = Clock::now();
  }
}

uintmax_t FileSize(const std::string& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  return ec ? 0 : size;
}

// The Recorder's thread writes the file header, then the attached stream's header
// and properties; once the size of `file` stops being just the header the thread runs.
Status WaitForRecorderThread(const std::string& file, const std::string& path, uintmax_t initial) {
  const auto deadline = Clock::now() + kRecorderStartLimit;
  while (Clock::now() < deadline) {
    const uintmax_t now = FileSize(file);
    if (now > initial && now > 0) {
      std::this_thread::sleep_for(kPoll * 4);  // let it finish the property records
      return Status::Ok();
    }
    std::this_thread::sleep_for(kPoll);
  }
  return Status::IOError(path + ": the OpenNI2 recorder did not start within 5 s");
}

Result<int> CountFramesInFile(const std::string& path, int timeout_ms) {
  FrameSourceOptions options;
  options.timeout_ms = timeout_ms;
  Result<std::unique_ptr<OpenNiFrameSource>> player = OpenNiFrameSource::Open(path, options);
  if (!player.ok()) return player.status();
  int expected_index = 0, count = 0;
  while (!(*player)->finished()) {
    Result<DepthFrame> frame = (*player)->Next();
    if (!frame.ok()) return (*player)->finished() ? Result<int>(count) : Result<int>(frame.status());
    if (count > 0 && static_cast<int>(frame->frame_number) != expected_index) {
      return Status::Corruption(path + ": frame " + std::to_string(expected_index) + " missing in playback");
    }
    expected_index = static_cast<int>(frame->frame_number) + 1;
    ++count;
  }
  return count;
}

Status Interrupted(const RecordRequest& r) { return Status::IOError(r.output_path + ": recording interrupted"); }

int TargetFrames(const RecordRequest& r, double fps) {
  if (r.frames > 0) return r.frames;
  return std::max(1, static_cast<int>(std::lround(r.seconds * fps)));
}

// Records into `file` (the temporary file beside r.output_path; messages name the latter).
Status RunRecorder(const RecordRequest& r, const std::string& file, OpenNiFrameSource& source, RecordReport& report,
                   const std::function<void(int, int)>& progress) {
  openni::Recorder recorder;
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(recorder.create(file.c_str()), r.output_path + ": create recorder"));
  const uintmax_t header_size = FileSize(file);
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(recorder.attach(source.stream(), false), r.output_path + ": attach stream"));
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(recorder.start(), r.output_path + ": start recorder"));
  Status status = WaitForRecorderThread(file, r.output_path, header_size);
  FrameCounter counter;
  source.stream().addNewFrameListener(&counter);
  if (status.ok()) status = source.Start();
  const auto deadline = [&] { return Clock::now() + std::chrono::milliseconds(r.timeout_ms); };
  auto give_up = deadline();
  int seen = 0;
  bool interrupted = false;
  while (status.ok() && counter.count() < report.frames_requested) {
    if (r.stop_requested && r.stop_requested()) {
      status = Interrupted(r);
      interrupted = true;
      break;
    }
    if (counter.count() > seen) seen = counter.count(), give_up = deadline();
    if (Clock::now() > give_up)
      status = Status::IOError(r.uri + ": no frame within " + std::to_string(r.timeout_ms) + " ms");
    if (progress) progress(seen, report.frames_requested);
    std::this_thread::sleep_for(kPoll);
  }
  if (interrupted) {
    // Nothing is kept, so nothing needs counting: the listener goes first, while
    // frames still come. (Stopped between two frames, a listener blocked in readFrame
    // waits for a frame that never comes, holding what removeNewFrameListener needs.)
    source.stream().removeNewFrameListener(&counter);
    source.Stop();
  } else {
    source.Stop();  // no frame after this one: all delivered frames are in the Recorder's queue
    WaitUntilSettled(counter);
    source.stream().removeNewFrameListener(&counter);
  }
  report.frames_delivered = counter.count();
  recorder.stop();
  recorder.destroy();  // writes what is queued, then closes the file
  return status;
}

}  // namespace

Result<RecordReport> RecordOni(const RecordRequest& r, const std::function<void(int, int)>& progress) {
  if (r.frames <= 0 && !(r.seconds > 0)) return Status::InvalidArgument("record: give a frame count or seconds > 0");
  // The recording goes to a temporary .oni beside the output (OpenNI2's player takes
  // files by their extension); it replaces the output only once it played back whole.
  Result<PendingFile> output = PendingFile::Begin(r.output_path, ".oni");
  if (!output.ok()) return output.status();
  const std::string& file = output->temp_path();
  OpenNiRuntime runtime;  // one OpenNI2 session for recording and verifying
  DEPTHCAP_RETURN_IF_ERROR(runtime.status());
  RecordReport report;
  {
    FrameSourceOptions live;  // an .oni source plays in real time: nobody steps it
    live.playback = OniPlayback::kRealTime;
    live.timeout_ms = r.timeout_ms;
    Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(r.uri, live);
    if (!source.ok()) return source.status();
    report.fps = (*source)->info().fps;
    report.width = (*source)->info().width;
    report.height = (*source)->info().height;
    report.frames_requested = TargetFrames(r, report.fps);
    DEPTHCAP_RETURN_IF_ERROR(RunRecorder(r, file, **source, report, progress));
  }
  Result<int> in_file = CountFramesInFile(file, r.timeout_ms);
  if (!in_file.ok()) return in_file.status().WithContext("verifying " + r.output_path);
  report.frames_in_file = *in_file;
  // Fewer frames in the file than the listener saw is a loss (gaps inside the file are
  // caught by CountFramesInFile); more is the listener lagging behind the Recorder.
  if (report.frames_in_file < report.frames_delivered) {
    return Status::Corruption(r.output_path + ": holds " + std::to_string(report.frames_in_file) +
                              " frames, the camera delivered " + std::to_string(report.frames_delivered));
  }
  if (r.stop_requested && r.stop_requested()) return Interrupted(r);
  DEPTHCAP_RETURN_IF_ERROR(output->Commit());
  return report;
}

}  // namespace depthcap
