// depthcap devices: what OpenNI2 sees — the drivers it loads, the devices with their
// names, vendors and URIs — and every URI form a camera can be named by (camera.uri,
// depthcapd --camera, depthcap record), the virtual camera's in full.
#include <cstdio>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "platform/openni/runtime.h"
#include "platform/virtualcam/uri.h"

namespace depthcap::app {
namespace {

// The URI forms, as `depthcap devices` and its --help print them.
constexpr const char* kUriForms =
    "  \"\" (empty)            the first device OpenNI2 lists (below)\n"
    "  freenect://N          Kinect v1 number N, from 0 (driver libDepthcapKinect.so.0,\n"
    "                        package depthcap-kinect; docs/kinect-v1.md)\n"
    "  VID/PID@BUS/ADDR      an Asus Xtion or PrimeSense camera (OpenNI2's own PS1080\n"
    "                        driver), as listed under devices\n"
    "  FILE.oni              an OpenNI2 recording, by path\n"
    "  depthcap-virtual://   the virtual camera (package depthcap-virtualcam; its forms\n"
    "                        are listed at the end)\n";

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
    std::printf(
        "usage: depthcap devices\n\nLists OpenNI2's drivers and devices, then the URI forms a camera is named\n"
        "by (camera.uri in depthcap.toml, depthcapd --camera, depthcap record URI):\n%s",
        kUriForms);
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
  std::printf("URI forms:\n%s", kUriForms);
  std::printf("virtual camera URIs:\n");
  std::printf("%s", virtualcam::VirtualCameraUriHelp());
  return 0;
}

const CommandRegistration kDevices{"devices", "", "list OpenNI2's drivers, devices and URIs", RunDevices, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
