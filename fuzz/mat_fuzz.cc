// Fuzz target: a .mat file through ReadRecording (the structure check, libmatio, the
// conversion to mm). Property: success means whole 320x240 frames.
#include "fuzz/fuzz_input.h"
#include "lib/io/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const std::string path = fuzz::WriteInputFile("input.mat", data, size);
  const Result<DepthSequence> seq = ReadRecording(path);
  if (!seq.ok()) {
    DEPTHCAP_FUZZ_CHECK(seq.status().message().find(path) == 0, seq.status().ToString());
    return 0;
  }
  DEPTHCAP_FUZZ_CHECK(!seq->frames.empty(), "no frames");
  for (const DepthFrame& f : seq->frames) {
    DEPTHCAP_FUZZ_CHECK(f.width == 320 && f.height == 240 && f.depth_mm.size() == 320u * 240u, "frame size");
  }
  return 0;
}
