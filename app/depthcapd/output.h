// OutputTarget: where the service sends each frame's user, user events and status
// (an OSC target over UDP in the daemon; a recorder in tests). A send error comes
// back as the Status (naming the target's address and the OS's reason); the service
// counts it, logs it (rate-limited, send_errors.h) and goes on.
// Thread-safety: called from the pipeline thread only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/pipeline/multi_pipeline.h"

namespace depthcap::daemon {

struct StatusReport {
  double fps = 0;                 // frames processed per second, recently
  std::string camera_state;       // CameraStateName()
  std::string database_identity;  // 16 hex digits
  uint64_t frames = 0;            // processed since start
  uint64_t dropped_frames = 0;    // replaced in the mailbox unprocessed
  double uptime_s = 0;
  uint64_t send_errors = 0;         // failed sends (any target) since start
  uint64_t users = 0;               // users present in the last frame processed
  uint64_t dropped_detections = 0;  // people left out since start (beyond matching.max_users)
};

class OutputTarget {
 public:
  virtual ~OutputTarget() = default;
  virtual std::string name() const = 0;
  // The users of one frame, by id. REQUIRES: not empty; every one user_present and
  // has_skeleton.
  virtual Status SendFrame(const std::vector<UserOutput>& users) = 0;
  virtual Status SendEvent(int user_id, PresenceChange change) = 0;
  // The leave event of every user this target announced and has not seen leave (a
  // stop, a lost camera, a target replaced by a reload); nothing when there is none.
  virtual Status SendLeaveAll() = 0;
  virtual Status SendStatus(const StatusReport& status) = 0;
};

}  // namespace depthcap::daemon
