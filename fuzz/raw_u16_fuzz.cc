// Fuzz target: raw .u16 frames: the input as one file, as a folder holding it (both
// through ReadRecording), and through ReadRawU16 at a size its length fits (width
// from the first byte). Property: success means a frame of the asked size.
//
// Inputs are small (-max_len in fuzz/targets): ReadRecording takes a file only at the
// Kinect sizes (320x240 or 640x480, 150 or 600 KiB), which it reads with ReadRawU16,
// the same code this target runs on small frames at many sizes. A whole frame per run
// made the target about 100 times slower for no code the small ones miss.
#include <filesystem>

#include "fuzz/fuzz_input.h"
#include "lib/io/raw_u16.h"
#include "lib/io/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  static const std::string folder = [] {
    const std::string f = fuzz::InputFolder() + "/frames";
    std::filesystem::create_directories(f);
    return f;
  }();
  const std::string path = fuzz::WriteInputFile("frames/frame.u16", data, size);
  (void)ReadRecording(path);
  const Result<DepthSequence> seq = ReadRecording(folder);
  if (seq.ok()) DEPTHCAP_FUZZ_CHECK(seq->frames.size() == 1, "one file, one frame");

  const int width = size > 0 ? 1 + data[0] % 64 : 1;
  const int height = static_cast<int>(size / 2 / static_cast<size_t>(width));
  const Result<DepthFrame> frame = ReadRawU16(path, width, height);
  if (frame.ok()) {
    DEPTHCAP_FUZZ_CHECK(frame->width == width && frame->height == height, "frame size");
  }
  return 0;
}
