// OpenNI2 itself: initialisation, the devices it sees, and where it loads drivers.
//
// OpenNI2 counts initialisations: each OpenNiRuntime initialises on construction and
// shuts down on destruction, so objects holding one may be created and destroyed in
// any order. Thread-safety: construct and destroy on one thread at a time.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

class OpenNiRuntime {
 public:
  OpenNiRuntime();
  ~OpenNiRuntime();
  OpenNiRuntime(const OpenNiRuntime&) = delete;
  OpenNiRuntime& operator=(const OpenNiRuntime&) = delete;

  // OK when OpenNI2 initialised (with 0 devices too).
  const Status& status() const { return status_; }

 private:
  Status status_;
};

struct OpenNiDeviceInfo {
  std::string uri;
  std::string name;
  std::string vendor;
  int usb_vendor_id = 0;
  int usb_product_id = 0;
};

// The devices OpenNI2 lists, in its order (the first is what an empty URI opens).
// REQUIRES: a live OpenNiRuntime with an OK status.
std::vector<OpenNiDeviceInfo> ListOpenNiDevices();

// The folder libOpenNI2.so.0 was loaded from in this process, and the drivers folder
// it loads from (<that folder>/OpenNI2/Drivers; /etc/openni2/OpenNI.ini may add a
// Repository). Empty when it cannot be found.
std::string OpenNiLibraryDir();
std::string OpenNiDriversDir();

// The lib*.so.0 files of the drivers folder, sorted: the drivers OpenNI2 tries.
std::vector<std::string> ListOpenNiDriverFiles();

}  // namespace depthcap
