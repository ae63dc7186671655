#include "lib/performer/bvh.h"

#include <charconv>
#include <cmath>

#include "lib/io/file_bytes.h"

namespace depthcap {
namespace {

struct Token {
  std::string_view text;
  int line = 0;
};

// Whitespace-separated words, braces always words of their own.
std::vector<Token> Tokenize(std::string_view s) {
  std::vector<Token> out;
  int line = 1;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') ++line;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    if (c != '{' && c != '}') {
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r' && s[j] != '\n' && s[j] != '{' && s[j] != '}')
        ++j;
    }
    out.push_back({s.substr(i, j - i), line});
    i = j;
  }
  return out;
}

bool ParseDouble(std::string_view t, double* out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), *out);
  return ec == std::errc() && end == t.data() + t.size() && std::isfinite(*out);
}

bool ChannelFromName(std::string_view n, BvhChannel* out) {
  static constexpr std::string_view kNames[] = {"Xposition", "Yposition", "Zposition",
                                                "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i) {
    if (n == kNames[i]) {
      *out = static_cast<BvhChannel>(i);
      return true;
    }
  }
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : tokens_(Tokenize(text)), source_(source) {}

  Result<BvhClip> Run() {
    clip_.source = source_;
    DEPTHCAP_RETURN_IF_ERROR(Expect("HIERARCHY"));
    DEPTHCAP_RETURN_IF_ERROR(Expect("ROOT"));
    DEPTHCAP_RETURN_IF_ERROR(ParseJoint(-1));
    DEPTHCAP_RETURN_IF_ERROR(Expect("MOTION"));
    DEPTHCAP_RETURN_IF_ERROR(ParseMotion());
    return std::move(clip_);
  }

 private:
  Status Error(const std::string& what) const {
    const int line = pos_ < tokens_.size() ? tokens_[pos_].line : (tokens_.empty() ? 1 : tokens_.back().line);
    const std::string at = pos_ < tokens_.size() ? "" : " (end of file)";
    return Status::Corruption(source_ + ":" + std::to_string(line) + ": " + what + at);
  }
  bool AtEnd() const { return pos_ >= tokens_.size(); }
  bool Next(std::string_view word) const { return !AtEnd() && tokens_[pos_].text == word; }

  Status Expect(std::string_view word) {
    if (!Next(word)) {
      const std::string found = AtEnd() ? "nothing" : "'" + std::string(tokens_[pos_].text) + "'";
      return Error("expected '" + std::string(word) + "', found " + found);
    }
    ++pos_;
    return Status::Ok();
  }

  Status Number(double* out, const char* what) {
    if (AtEnd() || !ParseDouble(tokens_[pos_].text, out)) {
      const std::string found = AtEnd() ? "nothing" : "'" + std::string(tokens_[pos_].text) + "'";
      return Error(std::string("expected a number (") + what + "), found " + found);
    }
    ++pos_;
    return Status::Ok();
  }

  Status Offset(Vec3* out) {
    DEPTHCAP_RETURN_IF_ERROR(Expect("OFFSET"));
    DEPTHCAP_RETURN_IF_ERROR(Number(&out->x, "OFFSET x"));
    DEPTHCAP_RETURN_IF_ERROR(Number(&out->y, "OFFSET y"));
    return Number(&out->z, "OFFSET z");
  }

  Status Channels(BvhJoint& j) {
    DEPTHCAP_RETURN_IF_ERROR(Expect("CHANNELS"));
    double n = 0;
    DEPTHCAP_RETURN_IF_ERROR(Number(&n, "channel count"));
    if (n < 0 || n > 6 || n != std::floor(n)) return Error("channel count must be 0..6");
    for (int i = 0; i < static_cast<int>(n); ++i) {
      BvhChannel c;
      if (AtEnd() || !ChannelFromName(tokens_[pos_].text, &c))
        return Error("expected " + std::to_string(static_cast<int>(n)) + " channel names (Xposition .. Zrotation)");
      j.channels.push_back(c);
      ++pos_;
    }
    j.first_channel = clip_.channel_count;
    clip_.channel_count += j.channels.size();
    return Status::Ok();
  }

  Status ParseEndSite(int joint) {
    DEPTHCAP_RETURN_IF_ERROR(Expect("Site"));
    DEPTHCAP_RETURN_IF_ERROR(Expect("{"));
    BvhJoint& j = clip_.joints[static_cast<size_t>(joint)];
    j.has_end_site = true;
    DEPTHCAP_RETURN_IF_ERROR(Offset(&j.end_offset));
    return Expect("}");
  }

  Status ParseJoint(int parent) {
    if (AtEnd() || tokens_[pos_].text == "{") return Error("expected a joint name");
    if (++depth_ > 64) return Error("joints nested too deeply");
    BvhJoint j;
    j.name = std::string(tokens_[pos_++].text);
    j.parent = parent;
    DEPTHCAP_RETURN_IF_ERROR(Expect("{"));
    DEPTHCAP_RETURN_IF_ERROR(Offset(&j.offset));
    DEPTHCAP_RETURN_IF_ERROR(Channels(j));
    const int self = static_cast<int>(clip_.joints.size());
    clip_.joints.push_back(std::move(j));
    while (!Next("}")) {
      if (Next("JOINT")) {
        ++pos_;
        DEPTHCAP_RETURN_IF_ERROR(ParseJoint(self));
      } else if (Next("End")) {
        ++pos_;
        DEPTHCAP_RETURN_IF_ERROR(ParseEndSite(self));
      } else {
        return Error("expected JOINT, End Site or '}' in joint '" + clip_.joints[static_cast<size_t>(self)].name + "'");
      }
    }
    --depth_;
    return Expect("}");
  }

  Status ParseMotion() {
    DEPTHCAP_RETURN_IF_ERROR(Expect("Frames:"));
    double frames = 0;
    DEPTHCAP_RETURN_IF_ERROR(Number(&frames, "frame count"));
    if (frames < 1 || frames != std::floor(frames) || frames > 1e7) return Error("bad frame count");
    DEPTHCAP_RETURN_IF_ERROR(Expect("Frame"));
    DEPTHCAP_RETURN_IF_ERROR(Expect("Time:"));
    DEPTHCAP_RETURN_IF_ERROR(Number(&clip_.frame_time_s, "frame time"));
    if (!(clip_.frame_time_s > 0)) return Error("frame time must be positive");
    clip_.frame_count = static_cast<size_t>(frames);
    return ParseFrames();
  }

  // One frame per line, channel_count numbers each.
  Status ParseFrames() {
    clip_.values.reserve(clip_.frame_count * clip_.channel_count);
    for (size_t f = 0; f < clip_.frame_count; ++f) {
      if (AtEnd())
        return Error("declares " + std::to_string(clip_.frame_count) + " frames but has " + std::to_string(f));
      const int line = tokens_[pos_].line;
      size_t n = 0;
      for (; !AtEnd() && tokens_[pos_].line == line; ++n) {
        double v = 0;
        DEPTHCAP_RETURN_IF_ERROR(Number(&v, "channel value"));
        clip_.values.push_back(v);
      }
      if (n != clip_.channel_count) {
        --pos_;
        return Error("frame " + std::to_string(f) + " has " + std::to_string(n) + " values, expected " +
                     std::to_string(clip_.channel_count));
      }
    }
    if (!AtEnd()) return Error("more frames than the declared " + std::to_string(clip_.frame_count));
    return Status::Ok();
  }

  std::vector<Token> tokens_;
  std::string source_;
  size_t pos_ = 0;
  int depth_ = 0;
  BvhClip clip_;
};

// A rigid transform: rotation matrix (row-major) and translation.
struct Transform {
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 t;
};

Vec3 Apply(const Transform& m, Vec3 v) {
  return {m.r[0][0] * v.x + m.r[0][1] * v.y + m.r[0][2] * v.z + m.t.x,
          m.r[1][0] * v.x + m.r[1][1] * v.y + m.r[1][2] * v.z + m.t.y,
          m.r[2][0] * v.x + m.r[2][1] * v.y + m.r[2][2] * v.z + m.t.z};
}

// m = m * R_axis(deg): a rotation applied before the ones already in m.
void RotateLocal(Transform& m, int axis, double deg) {
  const double c = std::cos(Radians(deg)), s = std::sin(Radians(deg));
  double q[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  q[a][a] = c, q[a][b] = -s, q[b][a] = s, q[b][b] = c;
  double out[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] = m.r[i][0] * q[0][j] + m.r[i][1] * q[1][j] + m.r[i][2] * q[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.r[i][j] = out[i][j];
}

Transform Compose(const Transform& parent, const Transform& local) {
  Transform out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.r[i][j] = parent.r[i][0] * local.r[0][j] + parent.r[i][1] * local.r[1][j] + parent.r[i][2] * local.r[2][j];
  out.t = Apply(parent, local.t);
  return out;
}

BvhFramePositions Positions(const BvhClip& clip, const double* values) {
  BvhFramePositions out;
  std::vector<Transform> global(clip.joints.size());
  for (size_t i = 0; i < clip.joints.size(); ++i) {
    const BvhJoint& j = clip.joints[i];
    Transform local;
    local.t = j.offset;
    for (size_t c = 0; c < j.channels.size(); ++c) {
      const double v = values ? values[j.first_channel + c] : 0.0;
      const int kind = static_cast<int>(j.channels[c]);
      if (kind < 3) {
        double* t[3] = {&local.t.x, &local.t.y, &local.t.z};
        *t[kind] += v;
      } else {
        RotateLocal(local, kind - 3, v);
      }
    }
    global[i] = j.parent < 0 ? local : Compose(global[static_cast<size_t>(j.parent)], local);
    out.joints.push_back(global[i].t);
    out.end_sites.push_back(j.has_end_site ? Apply(global[i], j.end_offset) : global[i].t);
  }
  return out;
}

}  // namespace

Result<BvhClip> ParseBvh(std::string_view text, const std::string& source) { return Parser(text, source).Run(); }

Result<BvhClip> ReadBvhFile(const std::string& path) {
  Result<std::string> text = ReadFileText(path);
  if (!text.ok()) return text.status();
  return ParseBvh(*text, path);
}

BvhFramePositions BvhPositions(const BvhClip& clip, size_t frame) {
  return Positions(clip, clip.values.data() + frame * clip.channel_count);
}

BvhFramePositions BvhRestPositions(const BvhClip& clip) { return Positions(clip, nullptr); }

}  // namespace depthcap
