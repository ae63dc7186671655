#include "platform/openni/runtime.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>

#include <OpenNI.h>

#include "platform/openni/oni_status.h"

namespace depthcap {

OpenNiRuntime::OpenNiRuntime() : status_(FromOpenNi(openni::OpenNI::initialize(), "OpenNI2 initialise")) {}

OpenNiRuntime::~OpenNiRuntime() {
  if (status_.ok()) openni::OpenNI::shutdown();
}

std::vector<OpenNiDeviceInfo> ListOpenNiDevices() {
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<OpenNiDeviceInfo> out;
  for (int i = 0; i < list.getSize(); ++i) {
    const openni::DeviceInfo& d = list[i];
    out.push_back({d.getUri(), d.getName(), d.getVendor(), d.getUsbVendorId(), d.getUsbProductId()});
  }
  return out;
}

std::string OpenNiLibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&oniGetVersion), &info) == 0 || info.dli_fname == nullptr) return "";
  std::error_code ec;
  const std::filesystem::path lib = std::filesystem::absolute(info.dli_fname, ec);
  return ec ? "" : lib.parent_path().string();
}

std::string OpenNiDriversDir() {
  const std::string lib = OpenNiLibraryDir();
  return lib.empty() ? "" : lib + "/OpenNI2/Drivers";
}

std::vector<std::string> ListOpenNiDriverFiles() {
  std::vector<std::string> out;
  std::error_code ec;
  const std::string dir = OpenNiDriversDir();
  if (dir.empty()) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("lib", 0) == 0 && name.size() > 6 && name.compare(name.size() - 5, 5, ".so.0") == 0) {
      out.push_back(name);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace depthcap
