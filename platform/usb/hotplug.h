// UsbHotplug: arrival and removal of the depth cameras depthcap knows (Kinect v1
// camera 045e:02ae, Asus Xtion / PrimeSense 1d27:0600 and 1d27:0601), through
// libusb's hot-plug callbacks, so a pulled cable is seen at once rather than at the
// next frame time-out, and a replugged camera is reopened without waiting out the
// back-off.
//
// Where libusb has no hot-plug support (no usbfs, a container, another OS) Start()
// says so (NotSupported "USB hot-plug unsupported: ...") and nothing is watched; the
// daemon then relies on frame time-outs alone.
//
// Thread-safety: Start/Stop from one thread; the callback runs on the watcher's own
// thread and must be thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

struct UsbCameraId {
  uint16_t vendor = 0, product = 0;
  const char* name = "";
};

// The cameras watched.
const std::vector<UsbCameraId>& WatchedUsbCameras();

struct UsbCameraEvent {
  bool arrived = false;  // false: removed
  uint16_t vendor = 0, product = 0;
  std::string description;  // "Kinect v1 (045e:02ae)"
};

class UsbHotplug {
 public:
  UsbHotplug();
  ~UsbHotplug();  // Stop()
  UsbHotplug(const UsbHotplug&) = delete;
  UsbHotplug& operator=(const UsbHotplug&) = delete;

  // Starts watching (cameras already plugged in are not reported). NotSupported when
  // hot-plug is unavailable here; IOError when libusb cannot start.
  Status Start(std::function<void(const UsbCameraEvent&)> on_event);
  // Stops and joins the watcher; bounded (~200 ms). Safe to call when not started.
  void Stop();
  bool watching() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace depthcap
