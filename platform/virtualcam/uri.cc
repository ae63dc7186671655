#include "platform/virtualcam/uri.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "lib/performer/scene.h"

namespace depthcap::virtualcam {
namespace {

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Result<std::string> PercentDecode(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out.push_back(text[i]);
      continue;
    }
    const int hi = i + 2 < text.size() ? HexValue(text[i + 1]) : -1;
    const int lo = hi >= 0 ? HexValue(text[i + 2]) : -1;
    if (lo < 0) return Status::InvalidArgument("bad percent escape in '" + text + "'");
    out.push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  return out;
}

using Query = std::map<std::string, std::string>;

Result<Query> ParseQuery(const std::string& query) {
  Query out;
  size_t start = 0;
  while (start < query.size()) {
    size_t end = query.find('&', start);
    if (end == std::string::npos) end = query.size();
    const std::string pair = query.substr(start, end - start);
    start = end + 1;
    if (pair.empty()) continue;
    const size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0) return Status::InvalidArgument("'" + pair + "' is not key=value");
    Result<std::string> value = PercentDecode(pair.substr(eq + 1));
    if (!value.ok()) return value.status();
    out[pair.substr(0, eq)] = *value;
  }
  return out;
}

Result<double> Number(const Query& q, const std::string& key, double fallback, double min, double max) {
  const auto it = q.find(key);
  if (it == q.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !(v >= min && v <= max)) {
    return Status::InvalidArgument(key + "=" + it->second + ": expected a number in [" + std::to_string(min) + ", " +
                                   std::to_string(max) + "]");
  }
  return v;
}

Status ParseResolution(const Query& q, VirtualCameraSpec& spec) {
  const auto it = q.find("res");
  if (it == q.end()) return Status::Ok();
  if (it->second == "320x240") {
    spec.width = 320, spec.height = 240;
  } else if (it->second == "640x480") {
    spec.width = 640, spec.height = 480;
  } else {
    return Status::InvalidArgument("res=" + it->second + ": expected 320x240 or 640x480");
  }
  return Status::Ok();
}

Result<SourceKind> KindFromName(const std::string& name) {
  if (name == "synthetic") return SourceKind::kSynthetic;
  if (name == "bvh") return SourceKind::kBvh;
  if (name == "msr") return SourceKind::kMsr;
  if (name == "raw") return SourceKind::kRaw;
  return Status::InvalidArgument("unknown kind '" + name + "' (expected synthetic, bvh, msr or raw)");
}

std::set<std::string> AllowedKeys(SourceKind kind) {
  switch (kind) {
    case SourceKind::kSynthetic:
      return {"motion", "height", "seed", "distance", "res", "fps", "loop", "people", "scene", "empty"};
    case SourceKind::kBvh: return {"file", "height", "seed", "distance", "res", "fps", "loop", "empty"};
    case SourceKind::kMsr: return {"file", "fps", "loop"};
    case SourceKind::kRaw: return {"dir", "fps", "loop"};
  }
  return {};
}

Status CheckKeys(const Query& q, SourceKind kind) {
  const std::set<std::string> allowed = AllowedKeys(kind);
  for (const auto& [key, value] : q) {
    if (allowed.count(key) == 0) {
      std::string list;
      for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
      return Status::InvalidArgument("unknown option '" + key + "' (this kind takes " + list + ")");
    }
  }
  return Status::Ok();
}

// people= and scene= (synthetic).
Status ParseScene(const Query& q, VirtualCameraSpec& spec) {
  Result<double> people = Number(q, "people", 1, 1, kMaxScenePeople);
  DEPTHCAP_RETURN_IF_ERROR(people.status());
  if (*people != std::floor(*people))
    return Status::InvalidArgument("people=" + q.at("people") + ": expected a whole number of people");
  spec.people = static_cast<int>(*people);
  if (const auto it = q.find("scene"); it != q.end()) {
    if (it->second.empty()) return Status::InvalidArgument("scene=: expected a scene name");
    spec.scene = it->second;
  }
  const Status layout = CheckSceneLayout(spec.people, spec.scene);
  if (!layout.ok() && q.count("scene") != 0) return layout.WithContext("scene=" + spec.scene);
  return layout;
}

Status FillSpec(const Query& q, VirtualCameraSpec& spec) {
  DEPTHCAP_RETURN_IF_ERROR(CheckKeys(q, spec.kind));
  const char* path_key = spec.kind == SourceKind::kRaw ? "dir" : "file";
  if (spec.kind != SourceKind::kSynthetic) {
    const auto it = q.find(path_key);
    if (it == q.end() || it->second.empty())
      return Status::InvalidArgument(std::string("missing ") + path_key + "=PATH");
    spec.path = it->second;
  }
  if (const auto it = q.find("motion"); it != q.end()) {
    spec.motion = it->second;
    for (char& c : spec.motion) c = c == '-' ? '_' : c;
  }
  const double height_fallback = spec.kind == SourceKind::kBvh ? 0 : spec.performer_height_mm;
  Result<double> height = Number(q, "height", height_fallback, spec.kind == SourceKind::kBvh ? 0 : 500, 2500);
  Result<double> seed = Number(q, "seed", spec.seed, 0, 4294967295.0);
  Result<double> distance = Number(q, "distance", spec.distance_mm, 800, 6000);
  Result<double> fps = Number(q, "fps", 0, 1, 120);
  Result<double> loop = Number(q, "loop", 1, 0, 1);
  Result<double> empty = Number(q, "empty", 0, 0, 60);
  for (const Result<double>* r : {&height, &seed, &distance, &fps, &loop, &empty})
    DEPTHCAP_RETURN_IF_ERROR(r->status());
  if (*loop != 0 && *loop != 1) return Status::InvalidArgument("loop takes 0 or 1");
  spec.performer_height_mm = *height;
  spec.seed = static_cast<uint32_t>(*seed);
  spec.distance_mm = *distance;
  spec.fps = *fps;
  spec.loop = *loop == 1;
  spec.empty_s = *empty;
  if (spec.kind == SourceKind::kSynthetic) DEPTHCAP_RETURN_IF_ERROR(ParseScene(q, spec));
  return ParseResolution(q, spec);
}

}  // namespace

bool IsVirtualCameraUri(const std::string& uri) { return uri.rfind(kScheme, 0) == 0; }

Result<VirtualCameraSpec> ParseVirtualCameraUri(const std::string& uri) {
  if (!IsVirtualCameraUri(uri)) return Status::InvalidArgument(uri + ": not a " + kScheme + " URI");
  const std::string rest = uri.substr(std::string(kScheme).size());
  const size_t question = rest.find('?');
  VirtualCameraSpec spec;
  Result<SourceKind> kind = KindFromName(rest.substr(0, question));
  if (!kind.ok()) return kind.status().WithContext(uri);
  spec.kind = *kind;
  Result<Query> query = ParseQuery(question == std::string::npos ? "" : rest.substr(question + 1));
  if (!query.ok()) return query.status().WithContext(uri);
  const Status filled = FillSpec(*query, spec);
  if (!filled.ok()) return filled.WithContext(uri);
  return spec;
}

const char* VirtualCameraUriHelp() {
  return "depthcap-virtual://synthetic[?motion=high-wave&height=1750&seed=1&distance=2500&res=320x240"
         "&people=1..4&scene=side-by-side|crossing|passing|mixed&empty=S]\n"
         "depthcap-virtual://bvh?file=PATH.bvh[&height=MM&seed=N&distance=MM&res=WxH&empty=S]\n"
         "depthcap-virtual://msr?file=PATH_sdepth.mat\n"
         "depthcap-virtual://raw?dir=FOLDER_OF_U16_FRAMES\n"
         "(every kind: loop=0|1, default 1; fps=N, default the source's rate; empty=S: S seconds\n"
         " of the room with nobody in it first, default 0)\n";
}

}  // namespace depthcap::virtualcam
