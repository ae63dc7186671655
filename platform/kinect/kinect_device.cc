#include "platform/kinect/kinect_device.h"

#include <sys/time.h>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "platform/kinect/freenect_library.h"

namespace depthcap::kinect {
namespace {

constexpr int kEventTimeoutUs = 100000;
// libusb's "interrupted" (LIBUSB_ERROR_INTERRUPTED): the event wait was cut short,
// not a device failure.
constexpr int kInterrupted = -10;

}  // namespace

KinectDevice::KinectDevice(std::string serial)
    : DepthDevice(KinectDepthStream::VideoMode(), std::move(serial), "depthcap-kinect 0.1 (libfreenect)") {}

Result<std::unique_ptr<KinectDevice>> KinectDevice::Open(int index, std::string serial) {
  std::unique_ptr<KinectDevice> d(new KinectDevice(std::move(serial)));
  const std::string label = "freenect://" + std::to_string(index);
  d->uri_ = label;
  if (freenect_init(&d->context_, nullptr) < 0) {
    d->context_ = nullptr;
    return Status::IOError(label + ": libfreenect did not start (freenect_init failed; USB access?)");
  }
  freenect_set_log_level(d->context_, FREENECT_LOG_WARNING);
  freenect_select_subdevices(d->context_, FREENECT_DEVICE_CAMERA);
  if (freenect_open_device(d->context_, &d->device_, index) < 0) {
    d->device_ = nullptr;
    return Status::NotFound(label +
                            ": libfreenect cannot open the Kinect (unplugged, or no USB permission: "
                            "docs/kinect-v1.md)");
  }
  freenect_set_user(d->device_, d.get());
  freenect_set_depth_callback(d->device_, &KinectDevice::OnDepth);
  if (freenect_set_depth_mode(d->device_, freenect_find_depth_mode(FREENECT_RESOLUTION_MEDIUM, FREENECT_DEPTH_11BIT)) <
      0) {
    return Status::IOError(label + ": libfreenect refused 640x480 11-bit depth");
  }
  d->ReadParameters();
  return d;
}

void KinectDevice::ReadParameters() {
  const FreenectLibrary& lib = FreenectLibrary::Get();
  if (lib.copy_registration != nullptr) {
    freenect_registration reg = lib.copy_registration(device_);
    const freenect_zero_plane_info& z = reg.zero_plane_info;
    DepthParameters p;
    p.dcmos_emitter_dist_cm = z.dcmos_emitter_dist;
    p.reference_distance_mm = z.reference_distance;
    p.reference_pixel_size_mm = z.reference_pixel_size;
    p.const_shift = reg.const_shift;
    lib.destroy_registration(&reg);
    // A device that answered nonsense keeps the nominal parameters.
    if (p.reference_distance_mm > 0 && p.reference_pixel_size_mm > 0 && p.dcmos_emitter_dist_cm > 0) parameters_ = p;
  }
  table_ = MakeRawToMmTable(parameters_);
}

KinectDevice::~KinectDevice() {
  stream_.reset();  // stops it
  StopDepth();
  if (device_ != nullptr) freenect_close_device(device_);
  if (context_ != nullptr) freenect_shutdown(context_);
}

Status KinectDevice::StartDepth(KinectDepthStream* stream) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (lost_.load()) return Status::IOError("the Kinect was lost; close the device and open it again");
  if (events_.joinable()) return Status::Ok();
  if (freenect_start_depth(device_) < 0) return Status::IOError("libfreenect could not start the depth stream");
  delivering_.store(stream);
  stopping_.store(false);
  events_ = std::thread([this] { EventLoop(); });
  return Status::Ok();
}

void KinectDevice::StopDepth() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!events_.joinable()) return;
  stopping_.store(true);
  events_.join();
  delivering_.store(nullptr);
  if (!lost_.load()) freenect_stop_depth(device_);
}

void KinectDevice::EventLoop() {
  while (!stopping_.load()) {
    timeval timeout{0, kEventTimeoutUs};
    const int result = freenect_process_events_timeout(context_, &timeout);
    if (result >= 0 || result == kInterrupted) continue;
    lost_.store(true);
    delivering_.store(nullptr);
    std::fprintf(stderr, "depthcap kinect driver: %s (%s): libfreenect's event loop failed (%d): camera lost\n",
                 uri_.c_str(), serial().c_str(), result);
    return;
  }
}

void KinectDevice::OnDepth(freenect_device* dev, void* data, uint32_t timestamp) {
  auto* self = static_cast<KinectDevice*>(freenect_get_user(dev));
  if (self == nullptr || data == nullptr) return;
  if (KinectDepthStream* stream = self->delivering_.load())
    stream->Deliver(static_cast<const uint16_t*>(data), timestamp);
}

oni::driver::StreamBase* KinectDevice::createStream(OniSensorType type) {
  if (type != ONI_SENSOR_DEPTH || stream_ != nullptr) return nullptr;
  stream_ = std::make_unique<KinectDepthStream>(*this, table_, FocalLengthPx(parameters_));
  return stream_.get();
}

void KinectDevice::destroyStream(oni::driver::StreamBase* stream) {
  if (stream == nullptr || stream != stream_.get()) return;
  stream_.reset();
}

}  // namespace depthcap::kinect
