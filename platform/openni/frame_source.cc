#include "platform/openni/frame_source.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <OpenNI.h>

#include "platform/openni/oni_status.h"
#include "platform/openni/runtime.h"

namespace depthcap {

struct OpenNiFrameSource::Impl {
  OpenNiRuntime runtime;  // first: shut down last
  openni::Device device;
  openni::VideoStream stream;
  FrameSourceOptions options;
  FrameSourceInfo info;
  Intrinsics intrinsics;
  bool started = false;
  bool finished = false;
  int frames_read = 0;

  // Closing an .oni player: libOniFile's player thread must not be walking or
  // feeding the stream when it is destroyed. That thread walks its stream list
  // without its lock (every 10 ms while no stream runs, without pause at the end of a
  // file), so destroying the stream under it crashed libOniFile now and then (about
  // 1 run in 10 of a test playing a file to its end); and a frame it was delivering
  // when the stream stopped crashed OpenNI2. So: manual speed and stop (no delivery
  // starts after this), a pause for a delivery in flight to land, then close the
  // device, which joins the thread, and only then destroy the stream. OpenNI2 skips
  // the driver's stream destruction once the device handle is gone: the player's
  // small stream object is leaked, once per file opened.
  ~Impl() {
    openni::PlaybackControl* playback = info.is_file ? device.getPlaybackControl() : nullptr;
    if (playback != nullptr) playback->setSpeed(-1.0f);
    stream.stop();
    if (playback != nullptr) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      device.close();
    }
    stream.destroy();
    device.close();  // a no-op when already closed
  }
};

namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Intrinsics FromFieldOfView(int width, int height, float hfov_rad, float vfov_rad) {
  Intrinsics k;
  k.fx = 0.5 * width / std::tan(0.5 * static_cast<double>(hfov_rad));
  k.fy = 0.5 * height / std::tan(0.5 * static_cast<double>(vfov_rad));
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

Status SetUpPlayback(OpenNiFrameSource::Impl& s) {
  openni::PlaybackControl* playback = s.device.getPlaybackControl();
  if (playback == nullptr) return Status::Ok();
  s.info.is_file = true;
  const float speed = s.options.playback == OniPlayback::kStepped ? -1.0f : 1.0f;
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(playback->setSpeed(speed), s.info.uri + ": set playback speed"));
  DEPTHCAP_RETURN_IF_ERROR(
      FromOpenNi(playback->setRepeatEnabled(s.options.repeat), s.info.uri + ": set playback repeat"));
  s.info.frame_count = s.options.repeat ? 0 : std::max(playback->getNumberOfFrames(s.stream), 0);
  return Status::Ok();
}

Status DescribeStream(OpenNiFrameSource::Impl& s) {
  const openni::VideoMode mode = s.stream.getVideoMode();
  if (mode.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM &&
      mode.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_100_UM) {
    return Status::NotSupported(s.info.uri + ": depth pixel format " + std::to_string(mode.getPixelFormat()) +
                                " is neither DEPTH_1_MM nor DEPTH_100_UM");
  }
  s.info.width = mode.getResolutionX();
  s.info.height = mode.getResolutionY();
  s.info.fps = mode.getFps();
  s.intrinsics = FromFieldOfView(s.info.width, s.info.height, s.stream.getHorizontalFieldOfView(),
                                 s.stream.getVerticalFieldOfView());
  int frames = 0;
  if (!s.info.is_file && s.stream.isPropertySupported(openni::STREAM_PROPERTY_NUMBER_OF_FRAMES) &&
      s.stream.getProperty(openni::STREAM_PROPERTY_NUMBER_OF_FRAMES, &frames) == openni::STATUS_OK) {
    s.info.frame_count = std::max(frames, 0);  // the virtual camera with loop=0
  }
  return Status::Ok();
}

Status OpenDevice(OpenNiFrameSource::Impl& s, const std::string& uri) {
  DEPTHCAP_RETURN_IF_ERROR(s.runtime.status());
  std::error_code ec;
  const bool names_a_file = uri.find("://") == std::string::npos;  // not a driver's URI
  if (names_a_file && EndsWith(uri, ".oni") && !std::filesystem::is_regular_file(uri, ec)) {
    return Status::NotFound(uri + ": no such .oni file");
  }
  const char* target = uri.empty() ? openni::ANY_DEVICE : uri.c_str();
  const std::string label = uri.empty() ? std::string("the first OpenNI2 device") : uri;
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(s.device.open(target), "cannot open " + label));
  const openni::DeviceInfo& d = s.device.getDeviceInfo();
  s.info.uri = d.getUri();
  s.info.name = d.getName();
  s.info.vendor = d.getVendor();
  // The player starts at open, at speed 1: set the speed at once so a short file
  // cannot reach its end before anyone reads (SetUpPlayback sets it again for the
  // stream). PlaybackControl::seek is not used: it blocks in the player.
  if (openni::PlaybackControl* playback = s.device.getPlaybackControl()) {
    playback->setSpeed(s.options.playback == OniPlayback::kStepped ? -1.0f : 1.0f);
  }
  if (!s.device.hasSensor(openni::SENSOR_DEPTH)) return Status::NotSupported(label + ": has no depth sensor");
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(s.stream.create(s.device, openni::SENSOR_DEPTH), label + ": depth stream"));
  DEPTHCAP_RETURN_IF_ERROR(SetUpPlayback(s));  // the player applies speed and repeat to existing streams
  return DescribeStream(s);
}

// The frame's depth into out.depth_mm (width and height set), which is filled from
// empty: millimetres row by row as they are (never cleared first), tenths of a
// millimetre rounded to millimetres.
void CopyDepth(const openni::VideoFrameRef& ref, bool tenths_of_mm, DepthFrame& out) {
  const auto* base = static_cast<const uint8_t*>(ref.getData());
  const int stride = ref.getStrideInBytes();
  const size_t width = static_cast<size_t>(out.width);
  out.depth_mm.clear();
  out.depth_mm.reserve(width * static_cast<size_t>(out.height));
  for (int v = 0; v < out.height; ++v) {
    const auto* row = reinterpret_cast<const uint16_t*>(base + static_cast<ptrdiff_t>(v) * stride);
    if (!tenths_of_mm) {  // millimetres already: the row as it is
      out.depth_mm.insert(out.depth_mm.end(), row, row + width);
      continue;
    }
    for (size_t u = 0; u < width; ++u) out.depth_mm.push_back(static_cast<uint16_t>((row[u] + 5) / 10));
  }
}

}  // namespace

OpenNiFrameSource::OpenNiFrameSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OpenNiFrameSource::~OpenNiFrameSource() = default;

Result<std::unique_ptr<OpenNiFrameSource>> OpenNiFrameSource::Open(const std::string& uri,
                                                                   const FrameSourceOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  DEPTHCAP_RETURN_IF_ERROR(OpenDevice(*impl, uri));
  return std::unique_ptr<OpenNiFrameSource>(new OpenNiFrameSource(std::move(impl)));
}

const FrameSourceInfo& OpenNiFrameSource::info() const { return impl_->info; }
bool OpenNiFrameSource::finished() const { return impl_->finished; }
openni::VideoStream& OpenNiFrameSource::stream() { return impl_->stream; }
openni::Device& OpenNiFrameSource::device() { return impl_->device; }

Status OpenNiFrameSource::Start() {
  if (impl_->started) return Status::Ok();
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(impl_->stream.start(), impl_->info.uri + ": start depth stream"));
  impl_->started = true;
  return Status::Ok();
}

void OpenNiFrameSource::Stop() {
  impl_->stream.stop();
  impl_->started = false;
}

Result<DepthFrame> OpenNiFrameSource::Next() {
  Impl& s = *impl_;
  const bool stepped = s.info.is_file && s.options.playback == OniPlayback::kStepped;
  if (stepped && s.info.frame_count > 0 && s.frames_read >= s.info.frame_count) s.finished = true;
  if (s.finished) return Status::NotFound(s.info.uri + ": end of stream");
  DEPTHCAP_RETURN_IF_ERROR(Start());
  openni::VideoStream* streams[] = {&s.stream};
  int ready = -1;
  const openni::Status waited = openni::OpenNI::waitForAnyStream(streams, 1, &ready, s.options.timeout_ms);
  if (waited != openni::STATUS_OK) {
    return FromOpenNi(waited, s.info.uri + ": no frame within " + std::to_string(s.options.timeout_ms) + " ms");
  }
  openni::VideoFrameRef ref;
  DEPTHCAP_RETURN_IF_ERROR(FromOpenNi(s.stream.readFrame(&ref), s.info.uri + ": read frame"));
  if (ref.getWidth() != s.info.width || ref.getHeight() != s.info.height) {
    return Status::Corruption(s.info.uri + ": frame of " + std::to_string(ref.getWidth()) + "x" +
                              std::to_string(ref.getHeight()) + " in a " + std::to_string(s.info.width) + "x" +
                              std::to_string(s.info.height) + " stream");
  }
  DepthFrame frame;  // its depth filled by CopyDepth, not cleared first
  frame.width = s.info.width, frame.height = s.info.height, frame.intrinsics = s.intrinsics;
  CopyDepth(ref, ref.getVideoMode().getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_100_UM, frame);
  frame.capture_time_us = static_cast<int64_t>(ref.getTimestamp());
  frame.frame_number = static_cast<uint64_t>(ref.getFrameIndex());
  ++s.frames_read;
  if (!stepped && s.info.frame_count > 0 && ref.getFrameIndex() >= s.info.frame_count) s.finished = true;
  return frame;
}

}  // namespace depthcap
