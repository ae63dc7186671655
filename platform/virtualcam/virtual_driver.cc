// The depthcap virtual camera as an OpenNI2 driver module (libDepthcapVirtual.so.0).
//
// At initialize it announces one device, kDefaultUri (the synthetic performer), so it
// is the first OpenNI2 lists. Any other depthcap-virtual:// URI is announced on demand
// through tryDevice, which OpenNI2 calls for a URI it does not know: the source is
// opened there (so a missing file fails openDevice with the reason in
// OpenNI::getExtendedError()) and kept for the deviceOpen that follows.
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <string>

#include <Driver/OniDriverAPI.h>

#include "platform/onidriver/driver.h"
#include "platform/virtualcam/frame_provider.h"
#include "platform/virtualcam/uri.h"
#include "platform/virtualcam/virtual_device.h"

namespace depthcap::virtualcam {
namespace {

class VirtualDriver : public onidriver::Driver {
 public:
  using Driver::Driver;

  OniStatus tryDevice(const char* uri) override {
    if (uri == nullptr || !IsVirtualCameraUri(uri)) return ONI_STATUS_ERROR;
    const std::string text(uri);
    if (text.size() >= ONI_MAX_STR) return Fail(text + ": URI longer than " + std::to_string(ONI_MAX_STR - 1));
    Result<Opened> opened = Open(text);
    if (!opened.ok()) return Fail(opened.status().ToString());
    const std::string name = opened->provider->description();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_[text] = std::move(*opened);
    }
    Announce(text, name);
    return ONI_STATUS_OK;
  }

  oni::driver::DeviceBase* deviceOpen(const char* uri, const char* /*mode*/) override {
    const std::string text(uri == nullptr ? "" : uri);
    Opened opened;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = pending_.find(text);
      if (it != pending_.end()) {
        opened = std::move(it->second);
        pending_.erase(it);
      }
    }
    if (opened.provider == nullptr) {
      Result<Opened> fresh = Open(text);
      if (!fresh.ok()) return FailOpen(fresh.status().ToString());
      opened = std::move(*fresh);
    }
    return new (std::nothrow) VirtualDevice(text, std::move(opened.provider), opened.loop);
  }

  void shutdown() override {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.clear();
  }

 private:
  struct Opened {
    std::unique_ptr<FrameProvider> provider;
    bool loop = true;
  };

  static Result<Opened> Open(const std::string& uri) {
    Result<VirtualCameraSpec> spec = ParseVirtualCameraUri(uri);
    if (!spec.ok()) return spec.status();
    Result<std::unique_ptr<FrameProvider>> provider = OpenFrameProvider(*spec);
    if (!provider.ok()) return provider.status().WithContext(uri);
    return Opened{std::move(*provider), spec->loop};
  }

  void AnnounceAtStart() override { Announce(kDefaultUri, "synthetic performer"); }

  void Announce(const std::string& uri, const std::string& name) {
    Driver::Announce(uri, "depthcap", "virtual camera (" + name + ")");
  }

  std::mutex mutex_;
  std::map<std::string, Opened> pending_;
};

}  // namespace
}  // namespace depthcap::virtualcam

ONI_EXPORT_DRIVER(depthcap::virtualcam::VirtualDriver)
