// MSR Action3D skeletons (skeleton3D.txt) and the mapping onto depthcap's 15 joints.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "lib/io/file_bytes.h"
#include "lib/io/msr_action3d.h"

namespace depthcap {
namespace {

// Parses "x y z confidence" (spaces or tabs); false on anything else.
bool ParseJointLine(std::string_view line, MsrJoint* out) {
  float values[4];
  const char* p = line.data();
  const char* end = line.data() + line.size();
  for (float& v : values) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || !std::isfinite(v)) return false;
    p = next;
  }
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  if (p != end) return false;
  *out = MsrJoint{values[0], values[1], values[2], values[3]};
  return true;
}

// Up to 60 bytes of `line` for a message: printable ASCII as it is, any other byte
// (a control character, binary data) as \xNN, so no raw bytes reach a terminal.
std::string Quote(std::string_view line) {
  std::string out;
  for (const char c : line.substr(0, 60)) {
    const auto b = static_cast<unsigned char>(c);
    if (b >= 0x20 && b < 0x7f && c != '\\') {
      out += c;
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += {'\\', 'x', kHex[b >> 4], kHex[b & 15]};
    }
  }
  return out;
}

// Our joint -> the dataset's 0-based joint index (see ../shared/data/README.md).
constexpr std::array<int, kJointCount> kMsrIndexOfJoint = {
    19,  // head
    2,   // neck
    3,   // torso <- spine
    0,   // l_shoulder
    7,   // l_elbow
    11,  // l_hand
    1,   // r_shoulder
    8,   // r_elbow
    12,  // r_hand
    4,   // l_hip
    13,  // l_knee
    17,  // l_foot
    5,   // r_hip
    14,  // r_knee
    18,  // r_foot
};

}  // namespace

Result<std::vector<MsrSkeleton>> ReadMsrSkeletons(const std::string& path) {
  Result<std::string> text = ReadFileText(path);
  if (!text.ok()) return text.status();
  std::vector<MsrSkeleton> out;
  MsrSkeleton current{};
  size_t joint = 0;
  size_t line_number = 0;
  std::string_view rest(*text);
  while (!rest.empty()) {
    const size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    if (!ParseJointLine(line, &current[joint])) {
      return Status::Corruption(path + ":" + std::to_string(line_number) +
                                ": expected four numbers 'x y z confidence', found '" + Quote(line) + "'");
    }
    if (++joint == current.size()) {
      out.push_back(current);
      joint = 0;
    }
  }
  if (joint != 0) {
    return Status::Corruption(path + ": truncated: the last skeleton has " + std::to_string(joint) + " of 20 joints");
  }
  if (out.empty()) return Status::Corruption(path + ": holds no skeleton");
  return out;
}

Skeleton MsrToSkeleton(const MsrSkeleton& msr, const Intrinsics& k) {
  Skeleton s;
  for (size_t j = 0; j < kJointCount; ++j) {
    const MsrJoint& m = msr[static_cast<size_t>(kMsrIndexOfJoint[j])];
    JointState& out = s.joints[j];
    out.position = Point3{m.x * 1000.0f, m.y * 1000.0f, m.z * 1000.0f};
    out.pixel = out.position.z > 0 ? Project(k, out.position) : Point2{};
    out.confidence = m.z > 0 ? 1.0f : 0.0f;
  }
  return s;
}

}  // namespace depthcap
