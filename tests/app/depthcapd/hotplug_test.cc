// USB hot-plug: no camera here, so only that watching starts and stops cleanly, or
// says plainly that hot-plug is unsupported.
#include <catch2/catch.hpp>

#include "platform/usb/hotplug.h"

using namespace depthcap;

TEST_CASE("the hot-plug watcher starts and stops cleanly, or reports hot-plug unsupported", "[daemon][usb]") {
  for (int round = 0; round < 3; ++round) {
    UsbHotplug watcher;
    const Status s = watcher.Start([](const UsbCameraEvent&) {});
    if (s.ok()) {
      CHECK(watcher.watching());
    } else {
      CHECK(s.code() == StatusCode::kNotSupported);
      CHECK(s.message().find("USB hot-plug unsupported") != std::string::npos);
      CHECK_FALSE(watcher.watching());
    }
    watcher.Stop();
    CHECK_FALSE(watcher.watching());
    watcher.Stop();  // twice is harmless
  }
  CHECK(WatchedUsbCameras().size() == 3);
  CHECK(WatchedUsbCameras()[0].vendor == 0x045e);
  CHECK(WatchedUsbCameras()[0].product == 0x02ae);
}
