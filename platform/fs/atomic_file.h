// Files written so that a reader sees either the old file or the whole new one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

// Writes `bytes` to "<path>.tmp-<pid>", flushes it to disk, then renames it over
// `path`. On failure the temporary file is removed, `path` is untouched, and the
// Status (IOError) names the path and the OS's reason.
Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace depthcap
