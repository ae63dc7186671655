// MSR Action3D sequences as an EnrollmentSource: the depth .mat file and its
// skeleton3D.txt ground truth (lib/io), read whole when the source is opened.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/enroll/enroll.h"
#include "lib/io/msr_action3d.h"

namespace depthcap {

// Errors name the file: unreadable, truncated, or the two files disagree in frame
// count (Corruption).
Result<std::unique_ptr<EnrollmentSource>> OpenMsrSource(const std::string& depth_path,
                                                        const std::string& skeleton_path);

// The label of an MSR sequence: name "a01_s01_e01", action "high arm wave", source
// "msr-action3d/a01_s01_e01".
MotionLabel MsrLabel(const MsrSequence& seq);

}  // namespace depthcap
