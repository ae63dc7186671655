// Recording any OpenNI2 source into an .oni file with openni::Recorder, losing no
// frame, and proving it by playing the file back.
//
// Order (the Recorder starts asynchronously and drops frames that arrive before its
// thread runs): open the source, attach the stream, start the Recorder, wait until
// its thread has written the stream's header into the file, only then start the
// stream. Every frame the stream delivers is counted by a listener; the recording
// stops once `frames` (or `seconds` worth of) frames have been delivered; then the
// file is played back stepped and must hold every delivered frame, in order.
//
// The recording is written to "<output_path>.tmp-<pid>.oni" beside the output and
// renamed over output_path only after that playback check passed: a failed recording
// (a source that stops, a full disk, missing frames) leaves an existing output file
// byte for byte as it was, and no temporary file behind. So does a recording stopped
// by RecordRequest::stop_requested (the command's SIGINT/SIGTERM).
// Thread-safety: one call at a time per output file.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "lib/core/status.h"

namespace depthcap {

struct RecordRequest {
  std::string uri;          // anything OpenNiFrameSource opens ("" = the first device)
  std::string output_path;  // the .oni to write (replaced on success; not a directory)
  int frames = 0;           // stop after this many frames, or
  double seconds = 0;       // after this many seconds at the stream's rate
  int timeout_ms = 3000;    // longest wait for one frame
  // Polled while recording and once more before the file replaces the output (may be
  // empty); true stops the recording, and nothing is written. Called on the calling
  // thread; it must be cheap (a flag a signal handler sets).
  std::function<bool()> stop_requested;
};

struct RecordReport {
  int frames_requested = 0;
  int frames_delivered = 0;  // seen by a listener while the Recorder ran: a lower bound
                             // of what reached the Recorder (recorder.cc says why)
  int frames_in_file = 0;    // found by playing the file back, consecutive
  double fps = 0;
  int width = 0, height = 0;
};

// `progress(done, total)` is called from the calling thread as frames arrive (may be
// empty). Errors: InvalidArgument when output_path is a directory; the source's (see
// frame_source.h); IOError if the file cannot be written; Corruption naming the counts
// when the file lacks frames; IOError "...: recording interrupted" after stop_requested.
Result<RecordReport> RecordOni(const RecordRequest& request,
                               const std::function<void(int done, int total)>& progress = {});

}  // namespace depthcap
