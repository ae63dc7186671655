// depthcap db enroll: recordings -> motions of a database. Sources: an MSR Action3D
// folder (--msr), one .mat depth file with its skeleton file, the synthetic
// performer's built-in motions (--synthetic), or any OpenNI2 source: an .oni file,
// the virtual camera or a camera (--oni / --uri, skeletons by --skeleton estimated, the
// database's joint model, or morph). Everything goes into
// one DatabaseEditor (a temp copy), so a failure or Ctrl-C leaves DB as it was.
// Re-enrolling a name already in DB keeps its UUID and raises its revision.
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "app/depthcap/args.h"
#include "app/depthcap/db_commands.h"
#include "app/depthcap/enroll_items.h"
#include "lib/enroll/msr_source.h"
#include "lib/enroll/performer_source.h"
#include "lib/performer/motion.h"
#include "lib/store/write.h"
#include "platform/openni/enroll_source.h"

namespace depthcap::app {
namespace {

// Every (motion, height) pair of the synthetic performer; "all" takes every motion.
Result<std::vector<EnrollItem>> SyntheticItems(const std::string& motions_text, const std::string& heights_text,
                                               uint32_t seed) {
  std::vector<std::string> motions;
  for (const std::string& m : SplitCommaList(motions_text)) {
    if (m.empty()) return Status::InvalidArgument("--synthetic: an empty motion name in '" + motions_text + "'");
    if (m == "all") {
      motions.insert(motions.end(), MotionNames().begin(), MotionNames().end());
    } else {
      motions.push_back(m);
    }
  }
  std::vector<double> heights;
  for (const std::string& h : SplitCommaList(heights_text)) {
    char* end = nullptr;
    const double v = std::strtod(h.c_str(), &end);
    if (h.empty() || *end != '\0') return Status::InvalidArgument("--heights: '" + h + "' is not a height in mm");
    heights.push_back(v);
  }
  std::vector<EnrollItem> items;
  for (const std::string& m : motions) {
    for (double h : heights) {
      SyntheticRecording r;
      r.motion = m;
      r.body.height_mm = h;
      r.placement.z_mm = 3000;
      r.seed = seed;
      items.push_back({[r] { return OpenSyntheticSource(r); }, SyntheticLabel(r), "synthetic " + m});
    }
  }
  return items;
}

// "N depth file(s) ha(s/ve) no skeleton file, not enrolled: A B C ..." on stderr, the
// first three named; nothing when `files` is empty.
void ReportDepthWithoutSkeleton(const std::string& dir, const std::vector<std::string>& files) {
  if (files.empty()) return;
  std::string names;
  for (size_t i = 0; i < files.size() && i < 3; ++i) names += " " + files[i];
  if (files.size() > 3) names += " ...";
  std::fprintf(stderr, "depthcap db enroll: %s: %zu depth file%s no skeleton file, not enrolled:%s\n", dir.c_str(),
               files.size(), files.size() == 1 ? " has" : "s have", names.c_str());
}

// The sequences of DIR (of `subjects`), and in *unpaired the depth files left out.
Result<std::vector<EnrollItem>> MsrItems(const std::string& dir, const std::set<int>& subjects,
                                         std::vector<std::string>* unpaired) {
  Result<std::vector<MsrSequence>> seqs = ListMsrSequences(dir, subjects, unpaired);
  if (!seqs.ok()) return seqs.status();
  std::vector<EnrollItem> items;
  for (const MsrSequence& s : *seqs) items.push_back(MsrItem(s));
  return items;
}

// One .mat file and its skeleton file. Named like MSR's (aAA_sSS_eEE_sdepth.mat) it is
// labelled as --msr labels it (name, action name, "msr-action3d/aAA_sSS_eEE"); else
// by its stem, no action, and its file name. `name` and `action` override when given.
EnrollItem MatItem(const std::string& mat, const std::string& skeleton_file, const std::string& name,
                   const std::string& action) {
  std::string stem = std::filesystem::path(mat).stem().string();
  if (stem.size() > 7 && stem.ends_with("_sdepth")) stem.resize(stem.size() - 7);
  MsrSequence seq;
  MotionLabel label;
  if (stem.size() == 11 && ParseMsrSequenceName(stem, &seq)) {
    label = MsrLabel(seq);
  } else {
    label.name = stem;
    label.source = std::filesystem::path(mat).filename().string();
  }
  if (!name.empty()) label.name = name;
  if (!action.empty()) label.action = action;
  return MsrItem(mat, skeleton_file, label);
}

// Same name in the database: keep its UUID, next revision.
void ApplyExisting(const std::vector<Motion>& existing, MotionLabel* label) {
  for (const Motion& m : existing) {
    if (m.name == label->name) {
      label->uuid = m.uuid;
      label->revision = m.revision + 1;
    }
  }
}

Result<std::unique_ptr<DatabaseEditor>> OpenOrCreate(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return DatabaseEditor::Begin(path);
  return DatabaseEditor::BeginNew(path, DescriptorParams{});
}

int EnrollAll(const std::string& db_path, const std::vector<EnrollItem>& items, SkeletonSource skeleton,
              int room_frames) {
  const auto start = std::chrono::steady_clock::now();
  Result<std::unique_ptr<DatabaseEditor>> editor = OpenOrCreate(db_path);
  if (!editor.ok()) return ReportDbFailure("enroll", editor.status());
  Result<std::vector<Motion>> existing = (*editor)->Motions();
  if (!existing.ok()) return ReportDbFailure("enroll", existing.status());
  Result<StoredJointModel> joint_model = (*editor)->JointModel();
  if (!joint_model.ok()) return ReportDbFailure("enroll", joint_model.status());
  EnrollOptions options;
  options.params = (*editor)->params();
  options.skeleton = skeleton;
  options.joint_model = joint_model->forest.get();
  options.joint_inference = joint_model->inference;
  options.room_frames = room_frames;
  EnrollStats total;
  size_t frames = 0;
  EnrollSink sink;
  sink.relabel = [&](size_t, MotionLabel* label) { ApplyExisting(*existing, label); };
  sink.put = [&](Motion motion) {
    frames += motion.frames.size();
    return (*editor)->PutMotion(motion);
  };
  if (Status s = EnrollEach(items, options, "enroll", sink, &total); !s.ok()) return ReportDbFailure("enroll", s);
  if (Status s = (*editor)->Commit(); !s.ok()) return ReportDbFailure("enroll", s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string room = total.room > 0 ? std::to_string(total.room) + " of the empty room learned, " : "";
  std::printf(
      "%s: enrolled %zu motions, %zu frames (of %zu read; %sskipped %zu without a person, %zu without an "
      "outline, %zu whose ground truth lacks joints) in %.1f s\n",
      db_path.c_str(), items.size(), frames, total.frames_read, room.c_str(), total.no_person, total.no_outline,
      total.no_truth, seconds);
  return 0;
}

}  // namespace

int RunDbEnroll(const std::vector<std::string>& args) {
  ArgParser p("db enroll", args);
  const std::string msr = p.Option("--msr", "");
  const std::string subjects_text = p.Option("--subjects", "");
  const std::string skeleton_text = p.Option("--skeleton", "truth");
  const std::string mat = p.Option("--mat", "");
  const std::string skeleton_file = p.Option("--skeleton-file", "");
  const std::string name = p.Option("--name", "");
  const std::string synthetic = p.Option("--synthetic", "");
  const std::string uri_option = p.Option("--uri", "");
  const std::string oni = p.Option("--oni", "");
  const long max_frames = p.IntOption("--frames", 0, 0, INT_MAX);
  const std::string heights = p.Option("--heights", "1750");
  const long seed = p.IntOption("--seed", 1, 0, UINT32_MAX);
  const std::string action = p.Option("--action", "");
  const long room_frames = p.IntOption("--learn-room", 0);
  const std::vector<std::string> pos = p.Positionals();
  std::set<int> subjects;
  if (!subjects_text.empty() && !ParseNumberList(subjects_text, 1, 99, &subjects))
    p.Error("--subjects takes a list like 1,3,5,7");
  if (skeleton_text != "truth" && skeleton_text != "morph" && skeleton_text != "estimated")
    p.Error("--skeleton is truth, morph or estimated");
  const std::string uri = oni.empty() ? uri_option : oni;
  const bool openni_source = !uri.empty();
  if (int(!msr.empty()) + int(!mat.empty()) + int(!synthetic.empty()) + int(!oni.empty()) + int(!uri_option.empty()) !=
      1) {
    p.Error("give one of --msr DIR, --mat FILE --skeleton-file FILE, --synthetic MOTIONS, --oni FILE or --uri URI");
  }
  if (openni_source && skeleton_text == "truth") {
    p.Error(
        "an OpenNI2 source has no ground-truth skeleton: add --skeleton estimated (a database with a joint "
        "model) or --skeleton morph");
  }
  if (!mat.empty() && skeleton_file.empty()) p.Error("--mat needs --skeleton-file");
  if (room_frames < 0 || room_frames > 900) p.Error("--learn-room takes 0..900 frames");
  if (room_frames > 0 && !openni_source) p.Error("--learn-room is for an OpenNI2 source (--oni or --uri)");
  if (p.Has("--frames") && !openni_source) p.Error("--frames is for an OpenNI2 source (--oni or --uri)");
  if (!p.Finish(1, 1)) return 2;
  const SkeletonSource skeleton = skeleton_text == "morph"       ? SkeletonSource::kMorphological
                                  : skeleton_text == "estimated" ? SkeletonSource::kEstimated
                                                                 : SkeletonSource::kGroundTruth;
  std::vector<EnrollItem> items;
  std::vector<std::string> unpaired;  // --msr's depth files without a skeleton file
  if (openni_source) {
    const int limit = static_cast<int>(max_frames);
    EnrollItem item{[uri, limit] { return OpenOpenNiEnrollmentSource(uri, limit); }, {}, uri};
    std::string stem = std::filesystem::path(uri).stem().string();
    item.label.name = name.empty() ? (stem.empty() ? uri : stem) : name;
    item.label.action = action;
    item.label.source = uri;
    items.push_back(item);
  } else if (!synthetic.empty()) {
    Result<std::vector<EnrollItem>> listed = SyntheticItems(synthetic, heights, static_cast<uint32_t>(seed));
    if (!listed.ok()) return ReportDbFailure("enroll", listed.status());
    items = std::move(*listed);
  } else if (!msr.empty()) {
    Result<std::vector<EnrollItem>> listed = MsrItems(msr, subjects, &unpaired);
    if (!listed.ok()) return ReportDbFailure("enroll", listed.status());
    items = std::move(*listed);
  } else {
    items.push_back(MatItem(mat, skeleton_file, name, action));
  }
  const int code = EnrollAll(pos[0], items, skeleton, static_cast<int>(room_frames));
  if (code == 0) ReportDepthWithoutSkeleton(msr, unpaired);
  return code;
}

}  // namespace depthcap::app
