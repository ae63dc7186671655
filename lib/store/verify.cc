#include "lib/store/verify.h"

#include "lib/store/load.h"
#include "lib/store/schema.h"
#include "lib/store/sqlite.h"

namespace depthcap {
namespace {

constexpr size_t kProblemsNamedBeforeWrite = 3;

Status IntegrityCheck(SqliteConnection& db, std::vector<std::string>* problems) {
  Result<SqliteStatement> check = db.Prepare("PRAGMA integrity_check(20)");
  if (!check.ok()) return check.status();
  for (int i = 0; i < 100; ++i) {
    Result<bool> row = check->Step();
    if (!row.ok()) {
      problems->push_back(row.status().message());
      return Status::Ok();
    }
    if (!*row) break;
    if (check->ColumnText(0) != "ok") problems->push_back("integrity_check: " + check->ColumnText(0));
  }
  return Status::Ok();
}

void CheckContent(const MotionDatabase& db, std::vector<std::string>* problems) {
  for (const Motion& m : db.motions) {
    if (ContentHash(m.frames) != m.content_hash) {
      problems->push_back("motion " + m.name + " (" + m.uuid + "): content hash mismatch");
    }
  }
  if (const std::string problem = IdentityProblem(db); !problem.empty()) problems->push_back(problem);
}

}  // namespace

Result<VerifyReport> VerifyDatabase(const std::string& path) {
  VerifyReport report;
  {
    Result<std::unique_ptr<SqliteConnection>> db = SqliteConnection::Open(path, OpenMode::kReadOnly);
    if (!db.ok()) return db.status();
    Result<int> version = ReadSchemaVersion(**db);
    if (!version.ok()) return version.status();
    DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(path, *version));
    report.schema_version = *version;
    DEPTHCAP_RETURN_IF_ERROR(IntegrityCheck(**db, &report.problems));
  }
  LoadOptions options;
  options.quick_check = false;
  options.verify_joint_model = true;
  Result<MotionDatabase> loaded = LoadMotionDatabase(path, options);
  if (!loaded.ok()) {
    // Locked, or sound but of another version (a joint model another inference made
    // the live skeletons with): not damage.
    const StatusCode code = loaded.status().code();
    if (code == StatusCode::kBusy || code == StatusCode::kNotSupported) return loaded.status();
    report.problems.push_back(loaded.status().message());
    return report;
  }
  report.motions = loaded->motions.size();
  report.frames = loaded->frame_count();
  report.identity = loaded->identity;
  CheckContent(*loaded, &report.problems);
  return report;
}

Status CheckBeforeWrite(const std::string& path) {
  Result<VerifyReport> report = VerifyDatabase(path);
  if (!report.ok()) return report.status();
  const std::vector<std::string>& problems = report->problems;
  if (problems.empty()) return Status::Ok();
  std::string text = path + ": damaged database, not changed (" + std::to_string(problems.size()) +
                     (problems.size() == 1 ? " problem" : " problems") + "): ";
  for (size_t i = 0; i < problems.size() && i < kProblemsNamedBeforeWrite; ++i) {
    text += (i > 0 ? "; " : "") + problems[i];
  }
  if (problems.size() > kProblemsNamedBeforeWrite) text += "; ...";
  return Status::Corruption(text + " (depthcap db verify lists them all; restore a good copy or re-enroll)");
}

}  // namespace depthcap
