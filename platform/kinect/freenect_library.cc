#include "platform/kinect/freenect_library.h"

#include <dlfcn.h>

#include <cstdlib>

#include "platform/kinect/fakenect_dump.h"

namespace depthcap::kinect {
namespace {

template <typename F>
F Lookup(void* handle, const char* name) {
  return handle == nullptr ? nullptr : reinterpret_cast<F>(dlsym(handle, name));
}

FreenectLibrary Load() {
  FreenectLibrary lib;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&freenect_init), &info) == 0 || info.dli_fname == nullptr) return lib;
  lib.path = info.dli_fname;
  // The library is loaded already (the driver links it): this only takes a handle.
  void* handle = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  lib.copy_registration = Lookup<FreenectLibrary::CopyRegistration>(handle, "freenect_copy_registration");
  lib.destroy_registration = Lookup<FreenectLibrary::DestroyRegistration>(handle, "freenect_destroy_registration");
  lib.list_device_attributes = Lookup<FreenectLibrary::ListAttributes>(handle, "freenect_list_device_attributes");
  lib.free_device_attributes = Lookup<FreenectLibrary::FreeAttributes>(handle, "freenect_free_device_attributes");
  if (lib.destroy_registration == nullptr) lib.copy_registration = nullptr;
  if (lib.free_device_attributes == nullptr) lib.list_device_attributes = nullptr;
  return lib;  // the handle stays open: the library stays loaded as long as the driver
}

}  // namespace

const FreenectLibrary& FreenectLibrary::Get() {
  static const FreenectLibrary lib = Load();
  return lib;
}

Result<std::string> FakenectDumpFromEnvironment() {
  const char* dir = std::getenv("FAKENECT_PATH");
  if (dir == nullptr || *dir == '\0') {
    return Status::InvalidArgument("fakenect (" + FreenectLibrary::Get().path +
                                   ") is loaded but FAKENECT_PATH is not set: set it to a fakenect dump folder");
  }
  Result<DumpSummary> summary = CheckFakenectDump(dir);
  if (!summary.ok()) return summary.status().WithContext("FAKENECT_PATH");
  return std::string(dir);
}

}  // namespace depthcap::kinect
