// Fuzz target: an MSR skeleton3D.txt through ReadMsrSkeletons, each skeleton mapped
// onto depthcap's 15 joints. Property: success means at least one whole skeleton.
#include "fuzz/fuzz_input.h"
#include "lib/io/msr_action3d.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const std::string path = fuzz::WriteInputFile("input_skeleton3D.txt", data, size);
  const Result<std::vector<MsrSkeleton>> skeletons = ReadMsrSkeletons(path);
  if (!skeletons.ok()) {
    DEPTHCAP_FUZZ_CHECK(skeletons.status().message().find(path) == 0, skeletons.status().ToString());
    return 0;
  }
  DEPTHCAP_FUZZ_CHECK(!skeletons->empty(), "no skeleton");
  const Intrinsics k = Intrinsics::KinectV1(kMsrWidth, kMsrHeight);
  for (const MsrSkeleton& s : *skeletons) (void)MsrToSkeleton(s, k);
  return 0;
}
