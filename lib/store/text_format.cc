#include "lib/store/text_format.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <sstream>

#include "lib/descriptor/projection.h"
#include "lib/forest/estimate.h"
#include "lib/forest/model_bytes.h"
#include "lib/store/load.h"

namespace depthcap {
namespace {

void AppendFloat(std::string* out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.9g", v);
  *out += buf;
}

void AppendSkeleton(std::string* out, const Skeleton& s) {
  for (const JointState& j : s.joints) {
    for (float v : {j.position.x, j.position.y, j.position.z, j.pixel.u, j.pixel.v, j.confidence}) AppendFloat(out, v);
  }
}

void AppendFrame(std::string* out, const MotionFrame& f) {
  *out += "frame " + std::to_string(f.frame_index);
  for (uint16_t v : f.descriptor.values) *out += " " + std::to_string(v);
  AppendSkeleton(out, f.skeleton);
  const StoredPersonStats& s = f.stats;
  *out += " " + std::to_string(s.pixel_count);
  for (int32_t v : {s.min_u, s.min_v, s.max_u, s.max_v}) *out += " " + std::to_string(v);
  AppendFloat(out, s.centroid_px.u);
  AppendFloat(out, s.centroid_px.v);
  *out += " " + std::to_string(s.median_depth_mm);
  for (float v : {s.centroid_mm.x, s.centroid_mm.y, s.centroid_mm.z}) AppendFloat(out, v);
  if (f.has_live) {
    *out += " live";
    AppendSkeleton(out, f.live);
  }
  if (!f.projection.empty()) {
    *out += " projection";
    for (uint16_t v : f.projection) *out += " " + std::to_string(v);
  }
  *out += "\n";
}

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// RFC 4648 base64 with '=' padding.
std::string Base64(const std::vector<uint8_t>& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = uint32_t{bytes[i]} << 16;
    if (n > 1) v |= uint32_t{bytes[i + 1]} << 8;
    if (n > 2) v |= bytes[i + 2];
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kBase64[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// false on a length not a multiple of 4, a character outside the alphabet or
// padding anywhere but at the end.
bool FromBase64(const std::string& text, std::vector<uint8_t>* out) {
  if (text.size() % 4 != 0) return false;
  int value_of[256];
  std::fill(std::begin(value_of), std::end(value_of), -1);
  for (int i = 0; i < 64; ++i) value_of[static_cast<uint8_t>(kBase64[i])] = i;
  out->clear();
  out->reserve(text.size() / 4 * 3);
  for (size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const size_t pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=' && text[i + 3] == '=') : 0;
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) {
      const int d = k < 4 - pad ? value_of[static_cast<uint8_t>(text[i + k])] : 0;
      if (d < 0) return false;
      v = (v << 6) | static_cast<uint32_t>(d);
    }
    out->push_back(static_cast<uint8_t>(v >> 16));
    if (pad < 2) out->push_back(static_cast<uint8_t>(v >> 8));
    if (pad < 1) out->push_back(static_cast<uint8_t>(v));
  }
  return true;
}

// Reads whitespace-separated fields of one line; any failure marks the reader bad.
class Fields {
 public:
  explicit Fields(const std::string& line) : in_(line) {}
  std::string Word() {
    std::string w;
    if (!(in_ >> w)) ok_ = false;
    return w;
  }
  long long Int(long long lo, long long hi) {
    const std::string w = Word();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(w.c_str(), &end, 10);
    if (w.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi) ok_ = false;
    return v;
  }
  float Float() {
    const std::string w = Word();
    char* end = nullptr;
    const float v = std::strtof(w.c_str(), &end);
    if (w.empty() || *end != '\0' || !std::isfinite(v)) ok_ = false;
    return v;
  }
  double Double() {
    const std::string w = Word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (w.empty() || *end != '\0' || !std::isfinite(v)) ok_ = false;
    return v;
  }
  // The next word into *w; false (and the reader still good) at the end of the line.
  bool More(std::string* w) { return static_cast<bool>(in_ >> *w); }
  bool Done() {
    std::string extra;
    return ok_ && !(in_ >> extra);
  }

 private:
  std::istringstream in_;
  bool ok_ = true;
};

void ParseSkeleton(Fields& f, Skeleton* out) {
  for (JointState& j : out->joints) {
    j.position = {f.Float(), f.Float(), f.Float()};
    j.pixel = {f.Float(), f.Float()};
    j.confidence = f.Float();
  }
}

bool ParseFrame(Fields& f, size_t k, MotionFrame* out) {
  out->frame_index = static_cast<uint32_t>(f.Int(0, UINT32_MAX));
  out->descriptor.values.resize(k);
  for (uint16_t& v : out->descriptor.values) v = static_cast<uint16_t>(f.Int(0, 65535));
  ParseSkeleton(f, &out->skeleton);
  StoredPersonStats& s = out->stats;
  s.pixel_count = static_cast<uint32_t>(f.Int(0, UINT32_MAX));
  for (int32_t* v : {&s.min_u, &s.min_v, &s.max_u, &s.max_v}) *v = static_cast<int32_t>(f.Int(INT32_MIN, INT32_MAX));
  s.centroid_px = {f.Float(), f.Float()};
  s.median_depth_mm = static_cast<uint16_t>(f.Int(0, 65535));
  s.centroid_mm = {f.Float(), f.Float(), f.Float()};
  // Optional parts, in this order: "live <skeleton>", "projection <32 values>".
  std::string word;
  bool more = f.More(&word);
  if (more && word == "live") {
    out->has_live = true;
    ParseSkeleton(f, &out->live);
    more = f.More(&word);
  }
  if (more && word == "projection") {
    out->projection.resize(kProjectionValues);
    for (uint16_t& v : out->projection) v = static_cast<uint16_t>(f.Int(0, 65535));
    more = false;
  }
  if (more) return false;
  return f.Done();
}

// The largest revision an export may carry: far beyond any count of re-enrolments,
// and far enough below INT64_MAX that the next revision (+1) can never overflow.
constexpr long long kMaxRevision = 1LL << 62;

bool ParseMotion(Fields& f, Motion* m, long long* frames) {
  m->uuid = f.Word();
  m->revision = f.Int(1, kMaxRevision);
  m->fps = f.Double();
  if (!(m->fps > 0)) return false;
  *frames = f.Int(0, INT32_MAX);
  m->created_at = f.Word();
  m->content_hash = f.Word();
  m->name = PercentDecode(f.Word());
  m->action = PercentDecode(f.Word());
  m->source = PercentDecode(f.Word());
  return f.Done();
}

struct Parser {
  const std::string& source;
  ImportedMotions out;
  long long expected_frames = -1;
  long long version = 0;  // the first line's
  bool ended = false;

  Status Error(size_t line, const std::string& what) const {
    return Status::Corruption(source + ":" + std::to_string(line) + ": " + what);
  }
  Status CloseMotion(size_t line) const {
    if (out.motions.empty()) return Status::Ok();
    const Motion& m = out.motions.back();
    if (static_cast<long long>(m.frames.size()) != expected_frames)
      return Error(line, m.name + ": frame count does not match");
    if (ContentHash(m.frames) != m.content_hash) return Error(line, m.name + ": content hash mismatch");
    return Status::Ok();
  }
  Status JointModelLine(size_t n, Fields& f) {
    if (!out.motions.empty() || out.joint_model.present()) return Error(n, "a joint-model line after the motions");
    if (version < 2) {
      return Status::NotSupported(source + ":" + std::to_string(n) +
                                  ": a version 1 export does not say which inference made its live skeletons; export "
                                  "the database again with this depthcap, or enroll its motions again");
    }
    const std::string sha = f.Word();
    const long long inference = f.Int(1, 1000000);
    const std::string text = f.Word();
    std::vector<uint8_t> bytes;
    if (!f.Done() || !FromBase64(text, &bytes)) return Error(n, "bad joint-model line");
    if (inference < forest::kOldestInference || inference > forest::kInferenceVersion) {
      return Status::NotSupported(source + ":" + std::to_string(n) + ": joint model of inference " +
                                  std::to_string(inference) + ", this depthcap runs inferences " +
                                  std::to_string(forest::kOldestInference) + " to " +
                                  std::to_string(forest::kInferenceVersion) + ": enroll its motions again");
    }
    if (JointModelSha256(bytes) != sha) return Error(n, "joint model: content hash mismatch");
    Result<forest::Forest> parsed = forest::ParseForest(bytes);
    if (!parsed.ok()) return Error(n, "joint model: " + parsed.status().message());
    out.joint_model.forest = std::make_shared<const forest::Forest>(std::move(*parsed));
    out.joint_model.sha256 = sha;
    out.joint_model.bytes = bytes.size();
    out.joint_model.inference = static_cast<int>(inference);
    return Status::Ok();
  }
  Status Line(size_t n, const std::string& line) {
    if (ended) return Error(n, "text after the end line");
    Fields f(line);
    const std::string kind = f.Word();
    if (n == 1) {
      version = f.Int(1, 2);
      return kind == "depthcap-motions" && f.Done() ? Status::Ok() : Error(n, "not a depthcap export (version 1 or 2)");
    }
    if (kind == "params") {
      const std::string id = f.Word();
      out.params.sample_count = static_cast<int>(f.Int(1, 4096));
      out.params.coefficients = static_cast<int>(f.Int(1, 4096));
      out.params.both_signs = f.Int(0, 1) == 1;
      if (!f.Done() || id != DescriptorParamsId(out.params)) return Error(n, "bad params line");
      return Status::Ok();
    }
    if (kind == "joint-model") return JointModelLine(n, f);
    if (kind == "motion") {
      DEPTHCAP_RETURN_IF_ERROR(CloseMotion(n));
      out.motions.emplace_back();
      return ParseMotion(f, &out.motions.back(), &expected_frames)
                 ? Status::Ok()
                 : Error(n,
                         "bad motion line (expected 'motion UUID REVISION FPS FRAMES CREATED HASH NAME ACTION SOURCE', "
                         "REVISION 1 to 2^62, FPS a number above 0)");
    }
    if (kind == "frame") {
      if (out.motions.empty()) return Error(n, "a frame before any motion");
      MotionFrame frame;
      if (!ParseFrame(f, static_cast<size_t>(out.params.coefficients), &frame)) return Error(n, "bad frame line");
      out.motions.back().frames.push_back(std::move(frame));
      return Status::Ok();
    }
    if (kind == "end") {
      DEPTHCAP_RETURN_IF_ERROR(CloseMotion(n));
      ended = true;
      return f.Int(0, INT32_MAX) == static_cast<long long>(out.motions.size()) && f.Done()
                 ? Status::Ok()
                 : Error(n, "motion count does not match");
    }
    return Error(n, "unknown record '" + kind + "'");
  }
};

}  // namespace

std::string PercentEncode(const std::string& text) {
  if (text.empty()) return "%";  // a lone % stands for the empty string
  std::string out;
  for (unsigned char c : text) {
    if (c > 0x20 && c < 0x7f && c != '%') {
      out.push_back(static_cast<char>(c));
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

std::string PercentDecode(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size()) {
      out.push_back(static_cast<char>(std::strtol(text.substr(i + 1, 2).c_str(), nullptr, 16)));
      i += 2;
    } else if (text[i] != '%') {
      out.push_back(text[i]);
    }
  }
  return out;
}

std::string ExportText(const DescriptorParams& params, const std::vector<Motion>& motions,
                       const StoredJointModel& joint_model) {
  // Version 2 only where its joint-model line needs it: older readers keep reading the rest.
  std::string out = joint_model.present() ? "depthcap-motions 2\n" : "depthcap-motions 1\n";
  out += "params " + DescriptorParamsId(params) + " " + std::to_string(params.sample_count) + " " +
         std::to_string(params.coefficients) + " " + (params.both_signs ? "1" : "0") + "\n";
  if (joint_model.present()) {
    out += "joint-model " + joint_model.sha256 + " " + std::to_string(joint_model.inference) + " " +
           Base64(forest::SerializeForest(*joint_model.forest)) + "\n";
  }
  for (const Motion& m : motions) {
    out += "motion " + m.uuid + " " + std::to_string(m.revision);
    AppendFloat(&out, m.fps);
    out += " " + std::to_string(m.frames.size()) + " " + m.created_at + " " + m.content_hash + " " +
           PercentEncode(m.name) + " " + PercentEncode(m.action) + " " + PercentEncode(m.source) + "\n";
    for (const MotionFrame& f : m.frames) AppendFrame(&out, f);
  }
  out += "end " + std::to_string(motions.size()) + "\n";
  return out;
}

Result<ImportedMotions> ParseExportText(const std::string& text, const std::string& source) {
  Parser parser{source, {}, -1, false};
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    DEPTHCAP_RETURN_IF_ERROR(parser.Line(++n, line));
  }
  if (!parser.ended) return Status::Corruption(source + ": ends before its end line (truncated?)");
  return std::move(parser.out);
}

}  // namespace depthcap
