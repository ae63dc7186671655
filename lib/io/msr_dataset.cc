// The layout of an MSR Action3D folder: depth/aAA_sSS_eEE_sdepth.mat beside
// skeleton/aAA_sSS_eEE_skeleton3D.txt.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include "lib/io/msr_action3d.h"

namespace depthcap {
namespace fs = std::filesystem;

bool ParseMsrSequenceName(const std::string& stem, MsrSequence* out) {
  int a = 0, s = 0, e = 0, used = 0;
  if (std::sscanf(stem.c_str(), "a%2d_s%2d_e%2d%n", &a, &s, &e, &used) != 3 || used != 11) return false;
  out->action = a;
  out->subject = s;
  out->repetition = e;
  return true;
}

std::string MsrSequence::name() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "a%02d_s%02d_e%02d", action, subject, repetition);
  return buf;
}

Result<std::vector<MsrSequence>> ListMsrSequences(const std::string& dir, std::vector<std::string>* unpaired) {
  const fs::path depth_dir = fs::path(dir) / "depth";
  const fs::path skeleton_dir = fs::path(dir) / "skeleton";
  std::error_code ec;
  for (const fs::path& p : {depth_dir, skeleton_dir}) {
    if (!fs::is_directory(p, ec)) {
      return Status::NotFound(p.string() + ": no such folder (an MSR Action3D folder holds depth/ and skeleton/)");
    }
  }
  std::vector<MsrSequence> out;
  std::vector<std::string> left_out;
  for (const fs::directory_entry& entry : fs::directory_iterator(depth_dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (!file.ends_with("_sdepth.mat")) continue;
    MsrSequence seq;
    const bool named = ParseMsrSequenceName(file, &seq);
    const fs::path skeleton = skeleton_dir / (seq.name() + "_skeleton3D.txt");
    if (!named || !fs::exists(skeleton, ec)) {
      left_out.push_back(file);
      continue;
    }
    seq.depth_path = entry.path().string();
    seq.skeleton_path = skeleton.string();
    out.push_back(seq);
  }
  if (ec) return Status::IOError(depth_dir.string() + ": cannot list: " + ec.message());
  if (unpaired != nullptr) {
    std::sort(left_out.begin(), left_out.end());
    *unpaired = std::move(left_out);
  }
  if (out.empty()) return Status::NotFound(dir + ": no sequence has both a depth and a skeleton file");
  std::sort(out.begin(), out.end(), [](const MsrSequence& x, const MsrSequence& y) {
    return std::tie(x.action, x.subject, x.repetition) < std::tie(y.action, y.subject, y.repetition);
  });
  return out;
}

Result<std::vector<MsrSequence>> ListMsrSequences(const std::string& dir, const std::set<int>& subjects,
                                                  std::vector<std::string>* unpaired) {
  Result<std::vector<MsrSequence>> all = ListMsrSequences(dir, unpaired);
  if (!all.ok() || subjects.empty()) return all;
  if (unpaired != nullptr) {
    std::erase_if(*unpaired, [&](const std::string& file) {
      MsrSequence seq;
      return ParseMsrSequenceName(file, &seq) && subjects.count(seq.subject) == 0;
    });
  }
  std::vector<MsrSequence> chosen;
  for (const MsrSequence& s : *all) {
    if (subjects.count(s.subject) > 0) chosen.push_back(s);
  }
  if (chosen.empty()) return Status::NotFound(dir + ": no sequence of the chosen subjects");
  return chosen;
}

const char* MsrActionName(int action) {
  static const char* const kNames[] = {"high arm wave", "horizontal arm wave", "hammer",        "hand catch",
                                       "forward punch", "high throw",          "draw x",        "draw tick",
                                       "draw circle",   "hand clap",           "two hand wave", "side-boxing",
                                       "bend",          "forward kick",        "side kick",     "jogging",
                                       "tennis swing",  "tennis serve",        "golf swing",    "pick up and throw"};
  if (action < 1 || action > 20) return "unknown action";
  return kNames[action - 1];
}

}  // namespace depthcap
