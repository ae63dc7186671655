// Writers of one database path exclude each other (write_lock.h): a second writer, in
// this process or another, is refused with Busy at once, so no update is lost; taking
// the lock sweeps the temporary copies of dead writers; errors name the database the
// caller gave and the cause, never the temporary copy.
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/verify.h"
#include "lib/store/write.h"
#include "lib/store/write_lock.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

namespace depthcap {
namespace {

namespace fs = std::filesystem;
using testing::MakeMotion;

void ExpectBusy(const Status& s, const std::string& path) {
  INFO(s.ToString());
  CHECK(s.code() == StatusCode::kBusy);
  CHECK_THAT(s.message(), Catch::StartsWith(path + ": ") && Catch::Contains("another program is changing") &&
                              Catch::Contains("try again when it has finished"));
}

// Runs `work` in a child process and returns the message it wrote ("" for success).
std::string InChild(const std::function<Status()>& work) {
  int pipe_fds[2];
  REQUIRE(::pipe(pipe_fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(pipe_fds[0]);
    const Status s = work();
    const std::string out = s.ok() ? "" : std::string(StatusCodeName(s.code())) + ": " + s.message();
    const ssize_t written = ::write(pipe_fds[1], out.data(), out.size());
    ::_exit(written == static_cast<ssize_t>(out.size()) ? 0 : 1);
  }
  ::close(pipe_fds[1]);
  std::string got;
  char buf[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
  ::close(pipe_fds[0]);
  int wstatus = 0;
  REQUIRE(::waitpid(pid, &wstatus, 0) == pid);
  REQUIRE(WIFEXITED(wstatus));
  REQUIRE(WEXITSTATUS(wstatus) == 0);
  return got;
}

void Touch(const std::string& path) { std::ofstream(path) << "x"; }

// A pid no process can have: beyond the kernel's largest.
pid_t ImpossiblePid() {
  long pid_max = 4194304;
  std::ifstream("/proc/sys/kernel/pid_max") >> pid_max;
  return static_cast<pid_t>(pid_max + 1);
}

TEST_CASE("a second writer of a path is refused with Busy until the first has renamed", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = testing::WriteDatabase(dir + "/a.db", {MakeMotion("first", 3, 1)});
  const std::string src = testing::WriteDatabase(dir + "/src.db", {MakeMotion("from_src", 3, 2)});
  Result<std::unique_ptr<DatabaseEditor>> first = DatabaseEditor::Begin(path);
  REQUIRE(first.ok());

  Result<std::unique_ptr<DatabaseEditor>> second = DatabaseEditor::Begin(path);
  REQUIRE_FALSE(second.ok());
  ExpectBusy(second.status(), path);
  Result<MergeReport> merged = MergeDatabases(path, src);
  REQUIRE_FALSE(merged.ok());
  ExpectBusy(merged.status(), path);
  Result<MergeReport> imported = MergeMotions(path, DescriptorParams{}, {MakeMotion("imported", 3, 3)});
  REQUIRE_FALSE(imported.ok());
  ExpectBusy(imported.status(), path);
  ExpectBusy(SnapshotDatabase(src, path), path);
  // Another process is refused as well.
  CHECK_THAT(InChild([&] { return DatabaseEditor::Begin(path).status(); }),
             Catch::StartsWith(std::string(StatusCodeName(StatusCode::kBusy)) + ": " + path +
                               ": another program is changing"));

  REQUIRE((*first)->PutMotion(MakeMotion("second", 3, 4)).ok());
  REQUIRE((*first)->Commit().ok());
  CHECK_FALSE(fs::exists(path + ".lock"));
  // Once renamed, the next writer builds on the first one's change: nothing is lost.
  REQUIRE(MergeDatabases(path, src).ok());
  Result<MotionDatabase> db = LoadMotionDatabase(path);
  REQUIRE(db.ok());
  CHECK(db->motions.size() == 3);
}

TEST_CASE("an abandoned writer releases its lock, and new files are locked too", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = dir + "/new.db";
  {
    Result<std::unique_ptr<DatabaseEditor>> creating = DatabaseEditor::BeginNew(path, DescriptorParams{});
    REQUIRE(creating.ok());
    Result<std::unique_ptr<DatabaseEditor>> also = DatabaseEditor::BeginNew(path, DescriptorParams{});
    REQUIRE_FALSE(also.ok());
    ExpectBusy(also.status(), path);
    ExpectBusy(CreateMotionDatabase(path, DescriptorParams{}), path);
  }  // abandoned: no file, no lock
  CHECK_FALSE(fs::exists(path));
  CHECK(fs::is_empty(dir));
  REQUIRE(CreateMotionDatabase(path, DescriptorParams{}).ok());
  CHECK(DatabaseEditor::Begin(path).ok());
}

TEST_CASE("a lock file left by a crashed writer does not block the next one", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = testing::WriteDatabase(dir + "/a.db", {MakeMotion("m", 3, 1)});
  Touch(path + ".lock");
  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  REQUIRE((*editor)->Commit().ok());
  CHECK_FALSE(fs::exists(path + ".lock"));
}

TEST_CASE("taking the lock removes dead writers' temporary copies, not live ones", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = testing::WriteDatabase(dir + "/a.db", {MakeMotion("m", 3, 1)});
  const std::string dead = path + ".tmp-" + std::to_string(ImpossiblePid());
  const std::string live = path + ".tmp-" + std::to_string(getppid());
  const std::vector<std::string> stale = {dead, dead + "-journal", dead + "-wal", dead + "-shm"};
  const std::vector<std::string> kept = {live, live + "-journal", path + ".tmp-12x",
                                         path + ".sync-tmp-" + std::to_string(ImpossiblePid()),
                                         dir + "/b.db.tmp-" + std::to_string(ImpossiblePid())};
  for (const std::string& f : stale) Touch(f);
  for (const std::string& f : kept) Touch(f);

  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  for (const std::string& f : stale) CHECK_FALSE(fs::exists(f));
  for (const std::string& f : kept) CHECK(fs::exists(f));
  editor->reset();

  // A snapshot's destination is swept as well.
  const std::string to = dir + "/snap.db";
  const std::string dead_snapshot = to + ".tmp-" + std::to_string(ImpossiblePid());
  Touch(dead_snapshot);
  REQUIRE(SnapshotDatabase(path, to).ok());
  CHECK_FALSE(fs::exists(dead_snapshot));
}

void ExpectNamed(const Status& s, StatusCode code, const std::string& path, const std::string& cause) {
  INFO(s.ToString());
  CHECK(s.code() == code);
  CHECK_THAT(s.message(), Catch::StartsWith(path + ": ") && Catch::Contains(cause) && !Catch::Contains(".tmp-"));
}

TEST_CASE("a write into a missing folder or a file names the database and the folder", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string missing = dir + "/no/such/x.db";
  ExpectNamed(CreateMotionDatabase(missing, DescriptorParams{}), StatusCode::kNotFound, missing,
              "no such folder " + dir + "/no/such");
  Touch(dir + "/file");
  const std::string under_file = dir + "/file/x.db";
  ExpectNamed(CreateMotionDatabase(under_file, DescriptorParams{}), StatusCode::kInvalidArgument, under_file,
              dir + "/file is not a folder");
  const std::string src = testing::WriteDatabase(dir + "/src.db", {MakeMotion("m", 3, 1)});
  ExpectNamed(SnapshotDatabase(src, missing), StatusCode::kNotFound, missing, "no such folder");
  ExpectNamed(MergeMotions(missing, DescriptorParams{}, {MakeMotion("n", 3, 2)}).status(), StatusCode::kNotFound,
              missing, "no such folder");
  CHECK(fs::exists(dir + "/file"));
}

TEST_CASE("a write into a read-only folder says it cannot write there and why", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string ro = dir + "/ro";
  fs::create_directory(ro);
  const std::string path = testing::WriteDatabase(ro + "/a.db", {MakeMotion("m", 3, 1)});
  REQUIRE(::chmod(ro.c_str(), 0555) == 0);
  const std::string message = InChild([&]() -> Status {
    // Root writes anywhere: the check runs as nobody.
    if (::getuid() == 0 && ::setuid(65534) != 0) return Status::IOError("cannot become nobody");
    const std::string errors = DatabaseEditor::Begin(path).status().message() + "\n" +
                               CreateMotionDatabase(ro + "/new.db", DescriptorParams{}).message() + "\n" +
                               SnapshotDatabase(path, ro + "/snap.db").message();
    return Status::IOError(errors);
  });
  ::chmod(ro.c_str(), 0755);
  CHECK_THAT(message, Catch::Contains(path + ": cannot write in folder " + ro + ": Permission denied") &&
                          Catch::Contains(ro + "/new.db: cannot write in folder " + ro + ": Permission denied") &&
                          Catch::Contains(ro + "/snap.db: cannot write in folder " + ro + ": Permission denied") &&
                          !Catch::Contains(".tmp-"));
  CHECK(std::distance(fs::directory_iterator(ro), fs::directory_iterator()) == 1);
}

TEST_CASE("a write the OS refuses names the database and the system's reason", "[store][lock]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = testing::WriteDatabase(dir + "/a.db", {MakeMotion("m", 3, 1)});
  const std::string message = InChild([&]() -> Status {
    std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limit = {};
    limit.rlim_cur = limit.rlim_max = 200 * 1024;  // files beyond 200 KB: EFBIG
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return Status::IOError("setrlimit failed");
    Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(path);
    if (!editor.ok()) return editor.status();
    for (int i = 0; i < 20; ++i) DEPTHCAP_RETURN_IF_ERROR((*editor)->PutMotion(MakeMotion("big", 80, 10 + i)));
    return (*editor)->Commit();
  });
  INFO(message);
  CHECK_THAT(message, Catch::StartsWith(std::string(StatusCodeName(StatusCode::kIOError)) + ": " + path + ": ") &&
                          Catch::Contains(std::strerror(EFBIG)) && !Catch::Contains(".tmp-"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // the copy is gone
  CHECK(VerifyDatabase(path)->problems.empty());
}

}  // namespace
}  // namespace depthcap
