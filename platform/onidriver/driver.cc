#include "platform/onidriver/driver.h"

#include <cstdio>

namespace depthcap::onidriver {

OniStatus Driver::initialize(oni::driver::DeviceConnectedCallback connected,
                             oni::driver::DeviceDisconnectedCallback disconnected,
                             oni::driver::DeviceStateChangedCallback state_changed, void* cookie) {
  const OniStatus status = DriverBase::initialize(connected, disconnected, state_changed, cookie);
  if (status != ONI_STATUS_OK) return status;
  AnnounceAtStart();
  return ONI_STATUS_OK;
}

OniStatus Driver::Fail(const std::string& message) {
  getServices().errorLoggerAppend("%s", message.c_str());
  return ONI_STATUS_ERROR;
}

oni::driver::DeviceBase* Driver::FailOpen(const std::string& message) {
  Fail(message);
  return nullptr;
}

void Driver::Announce(const std::string& uri, const std::string& vendor, const std::string& name,
                      uint16_t usb_vendor_id, uint16_t usb_product_id) {
  OniDeviceInfo info{};
  std::snprintf(info.uri, sizeof info.uri, "%s", uri.c_str());
  std::snprintf(info.vendor, sizeof info.vendor, "%s", vendor.c_str());
  std::snprintf(info.name, sizeof info.name, "%s", name.c_str());
  info.usbVendorId = usb_vendor_id;
  info.usbProductId = usb_product_id;
  deviceConnected(&info);
}

}  // namespace depthcap::onidriver
