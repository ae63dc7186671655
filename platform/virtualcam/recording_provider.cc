// Recordings (MSR .mat, folders of .u16) as a FrameProvider.
#include "platform/virtualcam/providers.h"

#include <filesystem>

#include "lib/io/recording.h"

namespace depthcap::virtualcam {
namespace {

class RecordingProvider : public FrameProvider {
 public:
  RecordingProvider(DepthSequence seq, double fps, std::string description)
      : seq_(std::move(seq)), fps_(fps), description_(std::move(description)) {}
  int width() const override { return seq_.frames[0].width; }
  int height() const override { return seq_.frames[0].height; }
  double fps() const override { return fps_; }
  size_t frame_count() const override { return seq_.frames.size(); }
  const Intrinsics& intrinsics() const override { return seq_.frames[0].intrinsics; }
  std::string description() const override { return description_; }
  DepthFrame Frame(size_t i) const override { return seq_.frames[i]; }

 private:
  DepthSequence seq_;
  double fps_;
  std::string description_;
};

Status CheckSameSize(const DepthSequence& seq) {
  for (const DepthFrame& f : seq.frames) {
    if (f.width != seq.frames[0].width || f.height != seq.frames[0].height) {
      return Status::Corruption(seq.source + ": frames differ in size");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<FrameProvider>> OpenRecordingProvider(const VirtualCameraSpec& spec) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool is_dir = fs::is_directory(spec.path, ec);
  if (spec.kind == SourceKind::kRaw && !is_dir) return Status::NotFound(spec.path + ": no such folder");
  if (spec.kind == SourceKind::kMsr && fs::path(spec.path).extension() != ".mat") {
    return Status::InvalidArgument(spec.path + ": msr expects a .mat file");
  }
  Result<DepthSequence> seq = ReadRecording(spec.path);
  if (!seq.ok()) return seq.status();
  if (seq->frames.empty()) return Status::Corruption(spec.path + ": no frames");
  DEPTHCAP_RETURN_IF_ERROR(CheckSameSize(*seq));
  const double fps = spec.fps > 0 ? spec.fps : seq->fps;
  std::string name = (spec.kind == SourceKind::kMsr ? "msr " : "raw ") + fs::path(spec.path).filename().string();
  return std::unique_ptr<FrameProvider>(new RecordingProvider(std::move(*seq), fps, std::move(name)));
}

}  // namespace depthcap::virtualcam
