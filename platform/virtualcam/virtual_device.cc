#include "platform/virtualcam/virtual_device.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "platform/onidriver/depth_stream.h"

namespace depthcap::virtualcam {
namespace {

std::string SerialOf(const std::string& uri) {
  return "virtual-" + std::to_string(std::hash<std::string>()(uri) % 1000000007u);
}

}  // namespace

VirtualDevice::VirtualDevice(const std::string& uri, std::unique_ptr<FrameProvider> provider, bool loop)
    : DepthDevice(onidriver::DepthVideoMode(provider->width(), provider->height(),
                                            static_cast<int>(std::lround(provider->fps()))),
                  SerialOf(uri), "depthcap-virtual 0.1"),
      provider_(std::move(provider)),
      loop_(loop) {}

VirtualDevice::~VirtualDevice() {
  for (auto& s : streams_) s->stop();
  streams_.clear();
}

oni::driver::StreamBase* VirtualDevice::createStream(OniSensorType type) {
  if (type != ONI_SENSOR_DEPTH) return nullptr;
  streams_.push_back(std::make_unique<VirtualDepthStream>(*provider_, loop_));
  return streams_.back().get();
}

void VirtualDevice::destroyStream(oni::driver::StreamBase* stream) {
  const auto it = std::find_if(streams_.begin(), streams_.end(), [stream](const auto& s) { return s.get() == stream; });
  if (it == streams_.end()) return;
  (*it)->stop();
  streams_.erase(it);
}

}  // namespace depthcap::virtualcam
