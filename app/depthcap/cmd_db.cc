// depthcap db: create, enroll, inspect, verify, edit, merge, export/import and snapshot
// motion databases (lib/store; the file format is in docs/database.md).
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/db_commands.h"
#include "lib/forest/estimate.h"
#include "lib/io/file_bytes.h"
#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/schema.h"
#include "lib/store/text_format.h"
#include "lib/store/write.h"
#include "platform/fs/atomic_file.h"

namespace depthcap::app {
namespace {

// Parses the subcommand's arguments: exactly `n` positionals, no options.
bool Positionals(const std::string& sub, const std::vector<std::string>& args, size_t n,
                 std::vector<std::string>* out) {
  ArgParser p("db " + sub, args);
  *out = p.Positionals();
  return p.Finish(n, n);
}

long long FileSize(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

int Create(const std::vector<std::string>& args) {
  ArgParser p("db create", args);
  DescriptorParams params;
  params.sample_count = static_cast<int>(p.IntOption("--m", params.sample_count, 8, 256));
  params.coefficients = static_cast<int>(p.IntOption("--k", params.coefficients, 1, 128));
  params.both_signs = p.Flag("--both-signs");
  const std::string model_path = p.Option("--joint-model", "");
  const std::vector<std::string> pos = p.Positionals();
  if (!p.Finish(1, 1)) return 2;
  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::BeginNew(pos[0], params);
  if (!editor.ok()) return ReportDbFailure("create", editor.status());
  if (!model_path.empty()) {
    Result<std::vector<uint8_t>> bytes = ReadFileBytes(model_path);
    if (!bytes.ok()) return ReportDbFailure("create", bytes.status());
    if (Status s = (*editor)->SetJointModel(*bytes); !s.ok())
      return ReportDbFailure("create", s.WithContext(model_path));
  }
  if (Status s = (*editor)->Commit(); !s.ok()) return ReportDbFailure("create", s);
  std::printf("%s: created (schema %d, descriptor %s, live skeleton: %s)\n", pos[0].c_str(), kSchemaVersion,
              DescriptorParamsId(params).c_str(), model_path.empty() ? "morphological" : "joint model");
  return 0;
}

// "none (...)" or the model's hash prefix, size and trees.
std::string DescribeJointModel(const StoredJointModel& m) {
  if (!m.present()) return "none (live skeleton: morphological)";
  std::string inference = "inference " + std::to_string(m.inference);
  if (m.inference < forest::kInferenceVersion) {
    inference += ": an older release's, kept for the motions enrolled into this file; new files get " +
                 std::to_string(forest::kInferenceVersion);
  }
  const size_t trees = m.forest->trees.size();
  return m.sha256.substr(0, 16) + " (" + std::to_string(m.bytes) + " bytes, " + std::to_string(trees) +
         (trees == 1 ? " tree, " : " trees, ") + inference + ")";
}

int Info(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("info", args, 1, &pos)) return 2;
  Result<MotionDatabase> db = LoadMotionDatabase(pos[0]);
  if (!db.ok()) return ReportDbFailure("info", db.status());
  std::printf(
      "file: %s\nschema_version: %d\nsupported_schema_version: %d\ndescriptor: %s\nidentity: %s\n"
      "joint_model: %s\nmotions: %zu\nframes: %zu\nsize_bytes: %lld\n",
      pos[0].c_str(), db->schema_version, kSchemaVersion, DescriptorParamsId(db->params).c_str(), db->identity.c_str(),
      DescribeJointModel(db->joint_model).c_str(), db->motions.size(), db->frame_count(), FileSize(pos[0]));
  return 0;
}

// `text` for a terminal: control characters and DEL as \n, \t, \r or \xNN, and a
// backslash doubled, so a name can neither break a line nor pass for another.
std::string Printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n' || c == '\t' || c == '\r') {
      out += c == '\n' ? "\\n" : c == '\t' ? "\\t" : "\\r";
    } else if (b < 0x20 || b == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", b);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

// The characters of UTF-8 `text` a terminal shows (its bytes but continuation bytes).
size_t DisplayWidth(const std::string& text) {
  size_t n = 0;
  for (const char c : text) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80 ? 1 : 0;
  return n;
}

// `text` followed by spaces up to `width` shown characters.
std::string PadTo(const std::string& text, size_t width) {
  const size_t shown = DisplayWidth(text);
  return text + std::string(shown < width ? width - shown : 0, ' ');
}

int List(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("list", args, 1, &pos)) return 2;
  Result<MotionDatabase> db = LoadMotionDatabase(pos[0]);
  if (!db.ok()) return ReportDbFailure("list", db.status());
  size_t width = 14;  // the name column: as wide as the longest name shown
  for (const Motion& m : db->motions) width = std::max(width, DisplayWidth(Printable(m.name)));
  std::printf("%-36s %4s %6s  %s %s\n", "uuid", "rev", "frames", PadTo("name", width).c_str(), "action");
  for (const Motion& m : db->motions) {
    std::printf("%-36s %4lld %6zu  %s %s\n", m.uuid.c_str(), static_cast<long long>(m.revision), m.frames.size(),
                PadTo(Printable(m.name), width).c_str(), Printable(m.action).c_str());
  }
  return 0;
}

int Verify(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("verify", args, 1, &pos)) return 2;
  Result<VerifyReport> r = VerifyDatabase(pos[0]);
  if (!r.ok()) return ReportDbFailure("verify", r.status());
  for (const std::string& problem : r->problems) {
    const bool named = problem.starts_with(pos[0] + ":");  // some of lib/store's name the file already
    std::fprintf(stderr, "%s%s%s\n", named ? "" : pos[0].c_str(), named ? "" : ": ", problem.c_str());
  }
  if (!r->problems.empty()) {
    const size_t n = r->problems.size();
    std::fprintf(stderr, "depthcap db verify: %s: damaged (%zu problem%s)\n", pos[0].c_str(), n, n == 1 ? "" : "s");
    return 1;
  }
  std::printf("%s: ok (schema %d, %zu motions, %zu frames, identity %s)\n", pos[0].c_str(), r->schema_version,
              r->motions, r->frames, r->identity.c_str());
  return 0;
}

int Remove(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("remove", args, 2, &pos)) return 2;
  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(pos[0]);
  if (!editor.ok()) return ReportDbFailure("remove", editor.status());
  Result<std::vector<Motion>> motions = (*editor)->Motions();
  if (!motions.ok()) return ReportDbFailure("remove", motions.status());
  std::vector<std::string> uuids;
  for (const Motion& m : *motions) {
    if (m.uuid == pos[1] || m.name == pos[1]) uuids.push_back(m.uuid);
  }
  if (uuids.empty()) return ReportDbFailure("remove", Status::NotFound(pos[0] + ": no motion '" + pos[1] + "'"));
  for (const std::string& uuid : uuids) {
    if (Status s = (*editor)->RemoveMotion(uuid); !s.ok()) return ReportDbFailure("remove", s);
  }
  if (Status s = (*editor)->Commit(); !s.ok()) return ReportDbFailure("remove", s);
  std::printf("%s: removed %zu motion(s)\n", pos[0].c_str(), uuids.size());
  return 0;
}

void PrintMerge(const std::string& dst, const MergeReport& r) {
  for (const std::string& c : r.conflicts) {
    std::fprintf(stderr, "%s: %s: same revision, other content: kept the destination's\n", dst.c_str(), c.c_str());
  }
  std::printf("%s: %zu added, %zu replaced by a newer revision, %zu unchanged", dst.c_str(), r.added, r.replaced,
              r.unchanged);
  if (r.duplicates > 0) std::printf(", %zu duplicate(s) in the input (same UUID, merged once)", r.duplicates);
  if (!r.conflicts.empty()) {
    std::printf(", %zu conflict(s) (same revision, other content: the destination's kept)", r.conflicts.size());
  }
  std::printf("\n");
}

int Merge(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("merge", args, 2, &pos)) return 2;
  Result<MergeReport> r = MergeDatabases(pos[0], pos[1]);
  if (!r.ok()) return ReportDbFailure("merge", r.status());
  PrintMerge(pos[0], *r);
  return 0;
}

int Migrate(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("migrate", args, 1, &pos)) return 2;
  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(pos[0]);
  if (!editor.ok()) return ReportDbFailure("migrate", editor.status());
  if (Status s = (*editor)->Commit(); !s.ok()) return ReportDbFailure("migrate", s);
  std::printf("%s: schema %d\n", pos[0].c_str(), kSchemaVersion);
  return 0;
}

// `text` on standard output, flushed; IOError when it cannot all be written.
Status WriteStdout(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    return Status::IOError("standard output: cannot write the export");
  }
  return Status::Ok();
}

// FILE "-" is standard output, written directly (the summary line then goes to
// stderr); any other FILE is replaced atomically.
int Export(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("export", args, 2, &pos)) return 2;
  LoadOptions options;
  options.verify_hashes = true;
  options.verify_joint_model = true;
  Result<MotionDatabase> db = LoadMotionDatabase(pos[0], options);
  if (!db.ok()) return ReportDbFailure("export", db.status());
  const std::string text = ExportText(db->params, db->motions, db->joint_model);
  const bool to_stdout = pos[1] == "-";
  const Status s =
      to_stdout ? WriteStdout(text) : WriteFileAtomically(pos[1], std::vector<uint8_t>(text.begin(), text.end()));
  if (!s.ok()) return ReportDbFailure("export", s);
  std::fprintf(to_stdout ? stderr : stdout, "%s: %zu motions, %zu frames\n",
               to_stdout ? "standard output" : pos[1].c_str(), db->motions.size(), db->frame_count());
  return 0;
}

int Import(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("import", args, 2, &pos)) return 2;
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(pos[1]);
  if (!bytes.ok()) return ReportDbFailure("import", bytes.status());
  Result<ImportedMotions> parsed = ParseExportText(std::string(bytes->begin(), bytes->end()), pos[1]);
  if (!parsed.ok()) return ReportDbFailure("import", parsed.status());
  Result<MergeReport> r = MergeMotions(pos[0], parsed->params, parsed->motions, parsed->joint_model);
  if (!r.ok()) return ReportDbFailure("import", r.status());
  PrintMerge(pos[0], *r);
  return 0;
}

int Snapshot(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("snapshot", args, 2, &pos)) return 2;
  if (Status s = SnapshotDatabase(pos[0], pos[1]); !s.ok()) return ReportDbFailure("snapshot", s);
  std::printf("%s: snapshot of %s\n", pos[1].c_str(), pos[0].c_str());
  return 0;
}

int SchemaVersion(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  if (!Positionals("schema-version", args, 0, &pos)) return 2;
  std::printf("%d\n", kSchemaVersion);
  return 0;
}

// The registry dispatches "depthcap db SUB ARGS" and answers --help (command.h).
const CommandRegistration kDb{
    "db",
    "build, check and maintain motion databases",
    {
        {"create", "DB [--m 128] [--k 16] [--both-signs] [--joint-model FILE]",
         "a new, empty database (with the learned joint estimator of depthcap train-pose)", Create},
        {"enroll",
         "DB --msr DIR [--subjects 1,3,5,7] [--skeleton truth|morph|estimated]\n"
         "DB --mat FILE --skeleton-file FILE [--name N] [--action A]\n"
         "DB --synthetic all|MOTION,... [--heights 1600,1750,...] [--seed S] [--skeleton truth|morph|estimated]\n"
         "DB (--oni FILE | --uri URI) --skeleton morph|estimated [--frames N] [--name N] [--action A]\n"
         "   [--learn-room N]",
         "add the motions of recordings (docs/database.md)", RunDbEnroll},
        {"info", "DB", "schema, descriptor, identity, counts and size", Info},
        {"list", "DB", "every motion: uuid, revision, frames, name, action", List},
        {"verify", "DB", "integrity check and a full load recomputing every hash", Verify},
        {"remove", "DB UUID|NAME", "remove motions by uuid or name", Remove},
        {"merge", "DST SRC", "add SRC's motions to DST (by uuid, the higher revision wins)", Merge},
        {"migrate", "DB", "bring DB to the newest schema", Migrate},
        {"export", "DB FILE|-", "every motion as text (depthcap-motions 1, 2 with a joint model); -: standard output",
         Export},
        {"import", "DB FILE", "merge an exported text file into DB (created when missing)", Import},
        {"snapshot", "DB OUT", "a consistent copy, also while the daemon reads DB", Snapshot},
        {"schema-version", "", "the newest schema this depthcap reads", SchemaVersion},
    }};

}  // namespace

int ReportDbFailure(const std::string& sub, const Status& status) {
  std::fprintf(stderr, "depthcap db %s: %s\n", sub.c_str(), status.message().c_str());
  return 1;
}

}  // namespace depthcap::app
