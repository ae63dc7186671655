// OpenNI2 recordings and devices as an EnrollmentSource (lib/enroll/enroll.h): an
// .oni file played stepped (every frame, deterministic), a virtual camera, or a real
// camera. They carry no ground-truth skeleton: enroll them with
// SkeletonSource::kMorphological.
#pragma once

#include <memory>
#include <string>

#include "lib/enroll/enroll.h"

namespace depthcap {

// Opens `uri` (anything OpenNiFrameSource opens). `max_frames` limits how many frames
// are read (0 = until the source ends). InvalidArgument when the source has no end
// (a live camera, a looping virtual camera) and max_frames is 0; the frame source's
// errors otherwise.
Result<std::unique_ptr<EnrollmentSource>> OpenOpenNiEnrollmentSource(const std::string& uri, int max_frames);

}  // namespace depthcap
