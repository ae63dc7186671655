// What both project OpenNI2 driver modules (libDepthcapVirtual, libDepthcapKinect)
// share on the driver side: OpenNI2's callbacks kept at initialize before the
// driver announces the devices it knows at start, errors reported through
// OpenNI::getExtendedError(), device announcements, and devices closed by deleting
// them (deviceOpen returns them made with new).
//
// A driver module defines its class and ends with ONI_EXPORT_DRIVER(Class); this
// header defines the XN_NEW / XN_DELETE that macro allocates with (XnLib, where
// OpenNI2's own drivers find them, is not shipped).
// Thread-safety: as OpenNI2 drives drivers.
#pragma once

#include <cstdint>
#include <new>
#include <string>

#include <Driver/OniDriverAPI.h>

#define XN_NEW(type, ...) new (std::nothrow) type(__VA_ARGS__)
#define XN_DELETE(p) delete (p)

namespace depthcap::onidriver {

class Driver : public oni::driver::DriverBase {
 public:
  using DriverBase::DriverBase;

  // Keeps the callbacks, then AnnounceAtStart().
  OniStatus initialize(oni::driver::DeviceConnectedCallback connected,
                       oni::driver::DeviceDisconnectedCallback disconnected,
                       oni::driver::DeviceStateChangedCallback state_changed, void* cookie) final;

  void deviceClose(oni::driver::DeviceBase* device) override { delete device; }

 protected:
  // The devices the driver lists before any URI is asked for (Announce each).
  virtual void AnnounceAtStart() = 0;

  // `message` for OpenNI::getExtendedError(); returns ONI_STATUS_ERROR.
  OniStatus Fail(const std::string& message);
  // The same, for a deviceOpen that fails: returns nullptr.
  oni::driver::DeviceBase* FailOpen(const std::string& message);

  // Tells OpenNI2 of a device: its URI, vendor and name (each cut to OpenNI2's field
  // size) and USB ids (0: none).
  void Announce(const std::string& uri, const std::string& vendor, const std::string& name, uint16_t usb_vendor_id = 0,
                uint16_t usb_product_id = 0);
};

}  // namespace depthcap::onidriver
