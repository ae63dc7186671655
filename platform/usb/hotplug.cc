#include "platform/usb/hotplug.h"

#include <atomic>
#include <cstdio>
#include <thread>

#include <libusb.h>

namespace depthcap {

const std::vector<UsbCameraId>& WatchedUsbCameras() {
  static const std::vector<UsbCameraId> ids{
      {0x045e, 0x02ae, "Kinect v1"}, {0x1d27, 0x0600, "Xtion"}, {0x1d27, 0x0601, "Xtion"}};
  return ids;
}

struct UsbHotplug::Impl {
  libusb_context* ctx = nullptr;
  std::vector<libusb_hotplug_callback_handle> handles;
  std::function<void(const UsbCameraEvent&)> on_event;
  std::atomic<bool> stopping{false};
  std::thread thread;
};

namespace {

std::string Describe(uint16_t vendor, uint16_t product) {
  const char* name = "camera";
  for (const UsbCameraId& id : WatchedUsbCameras()) {
    if (id.vendor == vendor && id.product == product) name = id.name;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s (%04x:%04x)", name, vendor, product);
  return buf;
}

int LIBUSB_CALL OnHotplug(libusb_context*, libusb_device* device, libusb_hotplug_event event, void* user) {
  auto* impl = static_cast<UsbHotplug::Impl*>(user);
  libusb_device_descriptor d{};
  if (libusb_get_device_descriptor(device, &d) != 0) return 0;
  UsbCameraEvent e;
  e.arrived = event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED;
  e.vendor = d.idVendor;
  e.product = d.idProduct;
  e.description = Describe(d.idVendor, d.idProduct);
  if (impl->on_event) impl->on_event(e);
  return 0;  // stay registered
}

Status Unsupported(const std::string& why) { return Status::NotSupported("USB hot-plug unsupported: " + why); }

}  // namespace

UsbHotplug::UsbHotplug() : impl_(std::make_unique<Impl>()) {}
UsbHotplug::~UsbHotplug() { Stop(); }

bool UsbHotplug::watching() const { return impl_->thread.joinable(); }

Status UsbHotplug::Start(std::function<void(const UsbCameraEvent&)> on_event) {
  if (watching()) return Status::Ok();
  if (!libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) return Unsupported("this libusb has no hot-plug capability");
  const int rc = libusb_init(&impl_->ctx);
  if (rc != 0) {
    impl_->ctx = nullptr;
    return Unsupported(std::string("libusb cannot start: ") + libusb_error_name(rc));
  }
  impl_->on_event = std::move(on_event);
  const auto events =
      static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT);
  for (const UsbCameraId& id : WatchedUsbCameras()) {
    libusb_hotplug_callback_handle h = 0;
    const int r = libusb_hotplug_register_callback(impl_->ctx, events, LIBUSB_HOTPLUG_NO_FLAGS, id.vendor, id.product,
                                                   LIBUSB_HOTPLUG_MATCH_ANY, OnHotplug, impl_.get(), &h);
    if (r != LIBUSB_SUCCESS) {
      Stop();
      return Unsupported(std::string("cannot register a callback: ") + libusb_error_name(r));
    }
    impl_->handles.push_back(h);
  }
  impl_->stopping = false;
  impl_->thread = std::thread([impl = impl_.get()] {
    while (!impl->stopping) {
      timeval tv{0, 200000};
      libusb_handle_events_timeout_completed(impl->ctx, &tv, nullptr);
    }
  });
  return Status::Ok();
}

void UsbHotplug::Stop() {
  impl_->stopping = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  for (libusb_hotplug_callback_handle h : impl_->handles) libusb_hotplug_deregister_callback(impl_->ctx, h);
  impl_->handles.clear();
  if (impl_->ctx) libusb_exit(impl_->ctx);
  impl_->ctx = nullptr;
}

}  // namespace depthcap
