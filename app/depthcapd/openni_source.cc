#include "app/depthcapd/openni_source.h"

#include <memory>

#include "platform/openni/runtime.h"

namespace depthcap::daemon {
namespace {

class OpenNiCaptureSource : public CaptureSource {
 public:
  explicit OpenNiCaptureSource(std::unique_ptr<OpenNiFrameSource> source) : source_(std::move(source)) {}
  Result<DepthFrame> Next() override { return source_->Next(); }
  std::string description() const override {
    const FrameSourceInfo& i = source_->info();
    return i.uri + " (" + i.name + ", " + std::to_string(i.width) + "x" + std::to_string(i.height) + ")";
  }
  double fps() const override { return source_->info().fps; }
  // An .oni without repeat, past its end (a finite virtual camera is a live camera).
  bool ended() const override { return source_->info().is_file && source_->finished(); }

 private:
  std::unique_ptr<OpenNiFrameSource> source_;
};

}  // namespace

SourceOpener OpenNiOpener(const std::string& uri, const FrameSourceOptions& options) {
  auto runtime = std::make_shared<std::unique_ptr<OpenNiRuntime>>();
  return [uri, options, runtime]() -> Result<std::unique_ptr<CaptureSource>> {
    if (!*runtime) *runtime = std::make_unique<OpenNiRuntime>();  // on the capture thread
    DEPTHCAP_RETURN_IF_ERROR((*runtime)->status());
    Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(uri, options);
    if (!source.ok()) return source.status();
    DEPTHCAP_RETURN_IF_ERROR((*source)->Start());
    return std::unique_ptr<CaptureSource>(new OpenNiCaptureSource(std::move(*source)));
  };
}

}  // namespace depthcap::daemon
