// The libfreenect this process loaded, and its optional parts.
//
// The driver links libfreenect.so.0.5 (Debian's libfreenect0.5) and calls only the
// functions both it and fakenect, the replay library with the same soname, export.
// The ones fakenect lacks are looked up at run time in the library actually loaded:
// freenect_copy_registration / freenect_destroy_registration (the device's
// zero-plane parameters) and freenect_list_device_attributes /
// freenect_free_device_attributes (serial numbers). Fakenect is recognised by their
// absence.
//
// Thread-safety: Get() is safe from any thread (initialised once).
#pragma once

#include <string>

#include <libfreenect.h>
#include <libfreenect_registration.h>

#include "lib/core/status.h"

namespace depthcap::kinect {

struct FreenectLibrary {
  using CopyRegistration = freenect_registration (*)(freenect_device*);
  using DestroyRegistration = int (*)(freenect_registration*);
  using ListAttributes = int (*)(freenect_context*, freenect_device_attributes**);
  using FreeAttributes = void (*)(freenect_device_attributes*);

  std::string path;  // the loaded file, e.g. /usr/lib/<triplet>/fakenect/libfreenect.so.0.5
  CopyRegistration copy_registration = nullptr;
  DestroyRegistration destroy_registration = nullptr;
  ListAttributes list_device_attributes = nullptr;
  FreeAttributes free_device_attributes = nullptr;

  bool fakenect() const { return copy_registration == nullptr; }

  static const FreenectLibrary& Get();
};

// Under fakenect: the dump FAKENECT_PATH names, checked (fakenect would exit(1) on a
// missing one). InvalidArgument when FAKENECT_PATH is unset; CheckFakenectDump's
// errors otherwise. Returns the folder.
Result<std::string> FakenectDumpFromEnvironment();

}  // namespace depthcap::kinect
