// The one place where an OpenNI2 status becomes a depthcap Status.
#pragma once

#include <string>

#include "lib/core/status.h"

namespace depthcap {

// `oni_status` is an openni::Status (as int, so this header needs no OpenNI2).
// OK for STATUS_OK; otherwise a Status naming `what` and carrying
// openni::OpenNI::getExtendedError()'s text: NotFound for NO_DEVICE, NotSupported
// for NOT_IMPLEMENTED / NOT_SUPPORTED, InvalidArgument for BAD_PARAMETER, IOError
// for a time-out or any other error.
Status FromOpenNi(int oni_status, const std::string& what);

}  // namespace depthcap
