// What the daemon hands to the OSC layer, and the Encoder that turns it into UDP
// datagrams for one target (docs/osc.md has every address, type tag and unit).
//
// Pure: bytes only, no sockets (platform/net sends). The bytes are written by our own
// OSC 1.0 writer (packet.h), not oscpack's OutboundPacketStream: Debian's liboscpack
// 1.1.0 typedefs osc::int32 as long on every 64-bit target but x86-64, so on arm64 its
// OutboundPacketStream constructor aborts (assert sizeof(osc::int32) == 4).
// By default every datagram is one OSC bundle with timetag 1 ("immediately"; receivers
// such as python-osc and liblo hold future-dated bundles back); with
// TargetFormat::bundles false every message is a datagram of its own (for clients such
// as node-osc that report bundles apart from messages), and the osceleton profile's
// user events are always plain messages, as OSCeleton sent them. Every datagram is
// shorter than TargetFormat::max_datagram_bytes (default 1400, safe under any
// Ethernet MTU): a frame that does not fit is split between joints into several
// bundles, each repeating the frame header. Strings longer than kMaxStringBytes are cut (at a UTF-8
// character boundary). Integers that OSC receivers may not take as 64-bit values
// (frame numbers, counters) are sent as int32 modulo 2^31.
//
// Thread-safety: an Encoder is used by one thread at a time (it remembers which users
// it announced); the value types and the parse functions are thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/core/status.h"

namespace depthcap::osc {

struct UserFrame {
  int user_id = 1;             // 1-based
  Skeleton skeleton;           // mm, camera frame (X right, Y up, Z away), confidences 0..1
  bool matched = false;        // a database motion explains the recent frames
  std::string motion_name;     // e.g. "a01_s01_e01"
  std::string action;          // e.g. "high arm wave"
  float progress = 0;          // 0..1 position of the aligned frame within the motion
  float match_cost = 0;        // matcher cost per window frame (lower = closer)
  float match_confidence = 0;  // 0..1
};

struct FrameMessage {
  uint64_t frame_number = 0;
  int64_t capture_time_us = 0;  // µs, the camera's clock
  std::vector<UserFrame> users;
};

enum class UserEvent { kEnter, kLeave };

// The 1 Hz heartbeat.
struct StatusMessage {
  double fps = 0;                 // frames per second over the last interval
  std::string camera_state;       // "streaming", "reconnecting", "ended", ...
  std::string database_identity;  // which motion database is loaded
  uint64_t frames = 0;            // frames processed since start
  uint64_t dropped_frames = 0;    // frames the camera delivered that were not processed
  double uptime_s = 0;            // s
  uint64_t send_errors = 0;       // datagrams not sent since start (all targets), see docs/osc.md
  // Added after send_errors, at the end, so receivers that read the first seven go on working:
  uint64_t users = 0;               // users present in the last frame processed
  uint64_t dropped_detections = 0;  // people left out since start (beyond max_users), see docs/osc.md
};

enum class Profile { kDepthcap, kOsceleton, kTouchDesigner };
// kOsceletonNormalised: OSCeleton's default coordinates, the picture its own sketches
// draw with `x * width, y * height`: x = (1280 + X) / 2560 (0 at the image's left, the
// person's right hand, +X, towards 1), y = (960 - Y) / 1920 (0 at the top),
// z = Z * 7.8125 / 10000, with X, Y, Z in mm in the camera frame (docs/osc.md).
enum class Units { kMillimetres, kMetres, kOsceletonNormalised };

// The units a target of profile `p` gets when its config names none: kOsceletonNormalised
// for the osceleton profile (what unmodified OSCeleton patches expect), else kMetres.
Units DefaultUnits(Profile p);

inline constexpr size_t kDefaultMaxDatagramBytes = 1400;
// Smaller limits are raised to this (576: what every IPv4 host must accept), larger
// ones lowered to kMaxMaxDatagramBytes (macOS drops UDP datagrams over about 9 KB).
inline constexpr size_t kMinMaxDatagramBytes = 576;
inline constexpr size_t kMaxMaxDatagramBytes = 9000;
inline constexpr size_t kMaxStringBytes = 127;  // longer string arguments are cut

struct TargetFormat {
  Profile profile = Profile::kDepthcap;
  Units units = Units::kMetres;
  // X -> -X: the picture flipped left-right (the camera frame is already the mirror
  // view; flipped, it is the camera's view). Joint names stay the person's own.
  bool mirror = false;
  std::vector<Joint> joints;  // joints sent; empty = all 15
  // Every datagram is strictly shorter than this many bytes (kept within
  // kMinMaxDatagramBytes..kMaxMaxDatagramBytes).
  size_t max_datagram_bytes = kDefaultMaxDatagramBytes;
  bool heartbeat = true;  // false: EncodeStatus returns nothing
  bool bundles = true;    // false: every message is a datagram of its own
};

using Datagram = std::vector<uint8_t>;

// Stateful per target: it remembers the users it announced, so that OSCeleton's
// /new_user and /new_skel go out once per user, before that user's first joints.
class Encoder {
 public:
  explicit Encoder(TargetFormat f);

  // One bundle per user (more when split), users in the given order. A user not yet
  // announced is announced first (as EncodeEvent(id, kEnter) would). Users missing
  // from a frame are not taken as gone: the caller sends kLeave.
  std::vector<Datagram> EncodeFrame(const FrameMessage& m);
  // kEnter for an announced user and kLeave for an unknown one give no datagram.
  std::vector<Datagram> EncodeEvent(int user_id, UserEvent e);
  // kLeave for every announced user, in id order (for a stop or a lost camera); then
  // no user is announced, so the next frame of a user announces it again.
  std::vector<Datagram> EncodeLeaveAll();
  // The heartbeat (one bundle, split between messages should it not fit under the
  // limit; one datagram per message without bundles), sent once a second by default.
  std::vector<Datagram> EncodeStatus(const StatusMessage& s);

  const TargetFormat& format() const { return format_; }

 private:
  TargetFormat format_;
  std::set<int> announced_;
};

// "depthcap", "osceleton", "touchdesigner"; anything else is InvalidArgument naming
// the word and the choices.
Result<Profile> ParseProfile(std::string_view name);
// "mm", "m", "normalised" (also "normalized").
Result<Units> ParseUnits(std::string_view name);
const char* ProfileName(Profile p);
const char* UnitsName(Units u);

}  // namespace depthcap::osc
