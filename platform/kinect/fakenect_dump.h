// Fakenect dumps: the folder libfreenect's replay library (fakenect) plays as if it
// were a Kinect v1, written from depth in mm and checked before fakenect reads it.
//
// Layout (as fakenect 0.5.3 reads it, fakenect/fakenect.c):
//   DIR/INDEX.txt                      one file name per line, played in order
//   DIR/d-<time>-<timestamp>.pgm       one depth frame: "P5 640 480 65535\n", then
//                                      640x480 raw 11-bit values, 2 bytes each
// <time> is the capture time in seconds ("%f"; fakenect sleeps the differences, so it
// sets the replay rate), <timestamp> the Kinect's 32-bit frame counter at 60 MHz
// ("%u"; fakenect hands it to the depth callback). The pixel bytes are copied to the
// callback as they are: libfreenect's own byte order (little-endian on x86-64 and
// arm64; fakenect-record writes them so), not the big-endian of the PGM standard.
// Other lines (r- colour frames, a- accelerometer states) are allowed and skipped by
// a depth-only reader.
//
// Fakenect calls exit(1) when FAKENECT_PATH, INDEX.txt or a listed file is missing
// and reads past the end of a short frame file: CheckFakenectDump finds all of these
// first, so a driver can refuse such a dump with a message instead.
//
// Thread-safety: the writer is used from one thread; CheckFakenectDump is pure I/O.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/status.h"
#include "platform/kinect/raw_depth.h"

namespace depthcap::kinect {

inline constexpr uint64_t kTimestampHz = 60000000;  // the Kinect's frame counter clock

struct DumpOptions {
  double fps = kFps;
  double start_time_s = 1700000000.0;
  // The counter starts 4 frames before its 32-bit wrap, as a long-running Kinect's
  // may, so every replay crosses the wrap.
  uint32_t start_timestamp = static_cast<uint32_t>(0x100000000ull - 4 * (kTimestampHz / kFps));
  DepthParameters parameters = DepthParameters::Nominal();  // mm -> raw
};

class FakenectDumpWriter {
 public:
  // Creates DIR (and its parents) if needed and removes an INDEX.txt in it (until
  // Finish() the folder is no complete dump). InvalidArgument for fps <= 0, IOError
  // naming DIR when it cannot be made.
  static Result<FakenectDumpWriter> Create(const std::string& dir, const DumpOptions& options = {});

  // Writes the next frame (mm -> raw by MmToRaw). InvalidArgument unless 640x480;
  // IOError naming the file.
  Status Add(const DepthFrame& frame);
  // Writes INDEX.txt (atomically and flushed to disk, last: a dump without it is
  // unfinished).
  Status Finish();

  size_t frames() const { return names_.size(); }
  const std::string& dir() const { return dir_; }

  // The file name of frame k: d-<time>-<timestamp>.pgm.
  std::string FrameName(uint64_t k) const;

 private:
  FakenectDumpWriter(std::string dir, const DumpOptions& options);
  std::string dir_;
  DumpOptions options_;
  MmToRawLookup lookup_;
  std::vector<std::string> names_;
};

struct DumpSummary {
  size_t depth_frames = 0;  // d- lines before the end (fakenect stops at an empty line)
  size_t lines = 0;         // lines fakenect will play
};

// What fakenect would die on: NotFound for a missing DIR, INDEX.txt or listed file,
// Corruption for a line that is not TYPE-TIME-TIMESTAMP, a depth file of the wrong
// size or without its one-line header. The message names the file.
Result<DumpSummary> CheckFakenectDump(const std::string& dir);

// The 640x480 raw values of a depth file of a dump (for tests and tools).
Result<std::vector<uint16_t>> ReadFakenectDepth(const std::string& path);

}  // namespace depthcap::kinect
