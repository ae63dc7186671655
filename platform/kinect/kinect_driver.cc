// The Kinect v1 as an OpenNI2 driver module (libDepthcapKinect.so.0), over
// libfreenect's C API.
//
// At initialize it announces freenect://0 .. freenect://N-1 for the N Kinects
// libfreenect counts (each announcement opens and closes a short-lived libfreenect
// context). A freenect:// URI OpenNI2 does not know (a Kinect plugged in later, or
// one reopened after it was lost) reaches tryDevice, which counts again. Under
// fakenect, the one replayed device is announced only when FAKENECT_PATH names a
// complete dump (fakenect would exit(1) otherwise); the reason for refusing one goes
// to stderr at initialize and to OpenNI::getExtendedError() on open.
//
// A lost device (kinect_device.h) delivers no more frames; it raises no
// device-disconnected event on purpose: OpenNI2 2.2 would drop the URI from its list
// while its DeviceDriver::tryDevice still answers "known" from a list of its own, so
// the URI could never be opened again in that process (depthcapd's reconnect would
// fail until a restart). Left listed, reopening it reaches deviceOpen, which opens
// the Kinect anew or fails with the reason while it is unplugged.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Driver/OniDriverAPI.h>
#include <libfreenect.h>

#include "platform/kinect/freenect_library.h"
#include "platform/kinect/kinect_device.h"
#include "platform/kinect/uri.h"
#include "platform/onidriver/driver.h"

namespace depthcap::kinect {
namespace {

constexpr uint16_t kMicrosoftVendorId = 0x045e;
constexpr uint16_t kKinectCameraProductId = 0x02ae;

// What libfreenect sees now: a serial per device (empty where unknown), or why not.
Result<std::vector<std::string>> CountDevices() {
  const FreenectLibrary& lib = FreenectLibrary::Get();
  if (lib.fakenect()) {
    Result<std::string> dump = FakenectDumpFromEnvironment();
    if (!dump.ok()) return dump.status();
    return std::vector<std::string>{"fakenect:" + std::filesystem::path(*dump).filename().string()};
  }
  freenect_context* context = nullptr;
  if (freenect_init(&context, nullptr) < 0) return Status::IOError("libfreenect did not start (freenect_init failed)");
  freenect_set_log_level(context, FREENECT_LOG_WARNING);
  std::vector<std::string> serials(static_cast<size_t>(std::max(freenect_num_devices(context), 0)));
  freenect_device_attributes* list = nullptr;
  if (!serials.empty() && lib.list_device_attributes != nullptr && lib.list_device_attributes(context, &list) >= 0) {
    size_t i = 0;
    for (freenect_device_attributes* a = list; a != nullptr && i < serials.size(); a = a->next, ++i) {
      if (a->camera_serial != nullptr) serials[i] = a->camera_serial;
    }
    lib.free_device_attributes(list);
  }
  freenect_shutdown(context);
  return serials;
}

class KinectDriver : public onidriver::Driver {
 public:
  using Driver::Driver;

  OniStatus tryDevice(const char* uri) override {
    if (uri == nullptr || !IsKinectUri(uri)) return ONI_STATUS_ERROR;
    Result<int> index = ParseKinectUri(uri);
    if (!index.ok()) return Fail(index.status().message());
    Result<std::vector<std::string>> devices = CountDevices();
    if (!devices.ok()) return Fail(std::string(uri) + ": " + devices.status().message());
    serials_ = *devices;
    if (*index >= static_cast<int>(serials_.size())) {
      return Fail(std::string(uri) + ": no such Kinect (libfreenect sees " + std::to_string(serials_.size()) + ")");
    }
    Announce(*index);
    return ONI_STATUS_OK;
  }

  oni::driver::DeviceBase* deviceOpen(const char* uri, const char* /*mode*/) override {
    const std::string text(uri == nullptr ? "" : uri);
    Result<int> index = ParseKinectUri(text);
    if (!index.ok()) return FailOpen(index.status().message());
    if (FreenectLibrary::Get().fakenect()) {
      Result<std::string> dump = FakenectDumpFromEnvironment();  // it may have gone since initialize
      if (!dump.ok()) return FailOpen(dump.status().WithContext(text).message());
    }
    const std::string serial = *index < static_cast<int>(serials_.size()) ? serials_[static_cast<size_t>(*index)] : "";
    Result<std::unique_ptr<KinectDevice>> device = KinectDevice::Open(*index, serial.empty() ? text : serial);
    if (!device.ok()) return FailOpen(device.status().message());
    return device->release();
  }

  void shutdown() override { serials_.clear(); }

 private:
  void AnnounceAtStart() override {
    Result<std::vector<std::string>> devices = CountDevices();
    if (!devices.ok()) {
      if (FreenectLibrary::Get().fakenect())
        std::fprintf(stderr, "depthcap kinect driver: %s\n", devices.status().message().c_str());
      return;  // no Kinect: the driver stays, with no devices
    }
    serials_ = *devices;
    for (size_t i = 0; i < serials_.size(); ++i) Announce(static_cast<int>(i));
  }

  void Announce(int index) {
    Driver::Announce(KinectUri(index), "Microsoft",
                     FreenectLibrary::Get().fakenect() ? "Kinect v1 (fakenect replay)" : "Kinect v1 (libfreenect)",
                     kMicrosoftVendorId, kKinectCameraProductId);
  }

  std::vector<std::string> serials_;
};

}  // namespace
}  // namespace depthcap::kinect

ONI_EXPORT_DRIVER(depthcap::kinect::KinectDriver)
