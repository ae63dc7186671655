// The subcommands of 'depthcap db' (cmd_db.cc dispatches; each returns an exit code:
// 0 success, 1 failure reported on stderr naming the file and the reason, 2 usage).
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap::app {

int RunDbEnroll(const std::vector<std::string>& args);

// Prints "depthcap db <sub>: <status message>" on stderr and returns 1.
int ReportDbFailure(const std::string& sub, const Status& status);

}  // namespace depthcap::app
