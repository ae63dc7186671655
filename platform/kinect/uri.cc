#include "platform/kinect/uri.h"

#include <cstring>

namespace depthcap::kinect {

std::string KinectUri(int index) { return std::string(kScheme) + std::to_string(index); }

bool IsKinectUri(const std::string& uri) { return uri.rfind(kScheme, 0) == 0; }

Result<int> ParseKinectUri(const std::string& uri) {
  if (!IsKinectUri(uri)) return Status::InvalidArgument(uri + ": not a freenect:// URI");
  const std::string number = uri.substr(std::strlen(kScheme));
  const bool digits =
      !number.empty() && number.size() <= 3 && number.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) return Status::InvalidArgument(uri + ": expected freenect://N with N a device number (0, 1, ...)");
  return std::stoi(number);
}

}  // namespace depthcap::kinect
