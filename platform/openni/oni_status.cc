#include "platform/openni/oni_status.h"

#include <OpenNI.h>

namespace depthcap {

Status FromOpenNi(int oni_status, const std::string& what) {
  const auto status = static_cast<openni::Status>(oni_status);
  if (status == openni::STATUS_OK) return Status::Ok();
  std::string detail = openni::OpenNI::getExtendedError();
  while (!detail.empty() && (detail.back() == '\n' || detail.back() == ' ')) detail.pop_back();
  for (char& c : detail) c = (c == '\n' || c == '\t') ? ' ' : c;
  const std::string message = what + (detail.empty() ? "" : ": " + detail);
  switch (status) {
    case openni::STATUS_NO_DEVICE: return Status::NotFound(message);
    case openni::STATUS_NOT_IMPLEMENTED:
    case openni::STATUS_NOT_SUPPORTED: return Status::NotSupported(message);
    case openni::STATUS_BAD_PARAMETER: return Status::InvalidArgument(message);
    case openni::STATUS_TIME_OUT: return Status::IOError(message + " (timed out)");
    default: return Status::IOError(message);
  }
}

}  // namespace depthcap
