// depthcap devices: what OpenNI2 sees — the drivers it loads, the devices with their
// names, vendors and URIs, and the virtual camera's URI forms.
#include <cstdio>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "platform/openni/runtime.h"
#include "platform/virtualcam/uri.h"

namespace depthcap::app {
namespace {

void PrintDrivers() {
  std::printf("OpenNI2 library: %s\n", OpenNiLibraryDir().c_str());
  std::printf("drivers (%s):\n", OpenNiDriversDir().c_str());
  const std::vector<std::string> drivers = ListOpenNiDriverFiles();
  if (drivers.empty()) std::printf("  (none: OpenNI2 can open no camera and no .oni file)\n");
  for (const std::string& d : drivers) std::printf("  %s\n", d.c_str());
}

void PrintDevices() {
  const std::vector<OpenNiDeviceInfo> devices = ListOpenNiDevices();
  std::printf("devices (%zu; the first is what an empty URI opens):\n", devices.size());
  for (size_t i = 0; i < devices.size(); ++i) {
    const OpenNiDeviceInfo& d = devices[i];
    std::printf("  %zu. %s — %s (usb %04x:%04x)\n     uri: %s\n", i + 1, d.name.c_str(), d.vendor.c_str(),
                static_cast<unsigned>(d.usb_vendor_id), static_cast<unsigned>(d.usb_product_id), d.uri.c_str());
  }
}

int RunDevices(const std::vector<std::string>& args) {
  ArgParser p("devices", args);
  if (p.HelpRequested()) {
    std::printf("usage: depthcap devices\n\nLists OpenNI2's drivers and devices, and the virtual camera's URIs.\n");
    return 0;
  }
  if (!p.Finish(0, 0)) return 2;
  OpenNiRuntime runtime;
  if (!runtime.status().ok()) {
    std::fprintf(stderr, "depthcap devices: %s\n", runtime.status().ToString().c_str());
    return 1;
  }
  PrintDrivers();
  PrintDevices();
  std::printf("virtual camera URIs (also .oni files by path):\n");
  std::printf("%s", virtualcam::VirtualCameraUriHelp());
  return 0;
}

const CommandRegistration kDevices{"devices", "", "list OpenNI2's drivers, devices and URIs", RunDevices, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
