// Reading whole files: the one place where a failed open or read becomes a Status.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

// The whole content of `path`. NotFound when it does not exist, IOError when it
// cannot be read (a folder, no permission), each message starting with the path.
Result<std::vector<uint8_t>> ReadFileBytes(const std::string& path);

// The same as text.
Result<std::string> ReadFileText(const std::string& path);

}  // namespace depthcap
