#include "lib/io/recording.h"

#include <algorithm>
#include <filesystem>

#include "lib/io/msr_action3d.h"
#include "lib/io/raw_u16.h"

namespace depthcap {
namespace fs = std::filesystem;
namespace {

constexpr double kRawFolderFps = 30.0;

bool HasExtension(const fs::path& p, const char* ext) { return p.extension() == ext; }

Result<DepthSequence> ReadRawFolder(const std::string& path) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(path, ec)) {
    if (HasExtension(e.path(), ".u16")) files.push_back(e.path());
  }
  if (ec) return Status::IOError(path + ": cannot list: " + ec.message());
  if (files.empty()) return Status::NotFound(path + ": folder holds no .u16 frame");
  std::sort(files.begin(), files.end());
  DepthSequence seq;
  seq.source = path;
  seq.fps = kRawFolderFps;
  for (size_t i = 0; i < files.size(); ++i) {
    Result<DepthFrame> frame = ReadRawU16(files[i].string());
    if (!frame.ok()) return frame.status();
    frame->frame_number = i;
    frame->capture_time_us = static_cast<int64_t>(static_cast<double>(i) * 1e6 / kRawFolderFps);
    seq.frames.push_back(std::move(*frame));
  }
  return seq;
}

}  // namespace

Result<DepthSequence> ReadRecording(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) return ReadRawFolder(path);
  if (!fs::exists(p, ec)) return Status::NotFound(path + ": no such file");
  if (HasExtension(p, ".mat")) return ReadMsrDepth(path);
  if (HasExtension(p, ".u16")) {
    Result<DepthFrame> frame = ReadRawU16(path);
    if (!frame.ok()) return frame.status();
    DepthSequence seq;
    seq.source = path;
    seq.fps = kRawFolderFps;
    seq.frames.push_back(std::move(*frame));
    return seq;
  }
  return Status::NotSupported(path + ": unknown recording type (expected .mat, .u16 or a folder of .u16 frames)");
}

}  // namespace depthcap
