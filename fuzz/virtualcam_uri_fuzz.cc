// Fuzz target: virtual-camera URIs through ParseVirtualCameraUri. Properties: only
// URIs of the scheme are accepted, and an accepted one has a positive image size and
// the file or folder its kind needs.
#include "fuzz/fuzz_input.h"
#include "platform/virtualcam/uri.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap::virtualcam;
  const std::string uri(depthcap::fuzz::AsText(data, size));
  const depthcap::Result<VirtualCameraSpec> spec = ParseVirtualCameraUri(uri);
  if (!spec.ok()) return 0;
  DEPTHCAP_FUZZ_CHECK(IsVirtualCameraUri(uri), uri);
  DEPTHCAP_FUZZ_CHECK(spec->width > 0 && spec->height > 0, uri);
  DEPTHCAP_FUZZ_CHECK(spec->kind == SourceKind::kSynthetic || !spec->path.empty(), uri);
  return 0;
}
