#include "lib/store/sqlite.h"

#include <sqlite3.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace depthcap {

namespace {

// What the OS said, for the failures where it said something.
std::string SystemReason(int rc, int system_errno) {
  const int primary = rc & 0xff;
  if (primary == SQLITE_FULL) return " (no space left on device)";
  const bool os_failed =
      primary == SQLITE_IOERR || primary == SQLITE_CANTOPEN || primary == SQLITE_READONLY || primary == SQLITE_PERM;
  if (!os_failed || system_errno == 0) return "";
  return std::string(" (") + std::strerror(system_errno) + ")";
}

}  // namespace

Status SqliteError(int rc, const std::string& file, const std::string& what, const char* reason, int system_errno) {
  const std::string message =
      file + ": " + what + ": " + (reason != nullptr ? reason : sqlite3_errstr(rc)) + SystemReason(rc, system_errno);
  switch (rc & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return Status::Busy(message + " (another program holds a lock on the database)");
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB: return Status::Corruption(message);
    case SQLITE_CANTOPEN: return Status::NotFound(message);
    case SQLITE_CONSTRAINT:
    case SQLITE_MISMATCH:
    case SQLITE_RANGE: return Status::InvalidArgument(message);
    default: return Status::IOError(message);
  }
}

Result<std::unique_ptr<SqliteConnection>> SqliteConnection::Open(const std::string& path, OpenMode mode,
                                                                 int busy_timeout_ms, const std::string& name) {
  const std::string shown = name.empty() ? path : name;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Status::InvalidArgument(shown + ": is a folder, not a database file");
  if (mode != OpenMode::kCreate && !std::filesystem::is_regular_file(path, ec)) {
    return Status::NotFound(shown + ": no such database file");
  }
  int flags = SQLITE_OPEN_NOMUTEX;
  if (mode == OpenMode::kReadOnly) flags |= SQLITE_OPEN_READONLY;
  if (mode == OpenMode::kReadWrite) flags |= SQLITE_OPEN_READWRITE;
  if (mode == OpenMode::kCreate) flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  sqlite3* db = nullptr;
  errno = 0;
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    const int os_errno = db != nullptr && sqlite3_system_errno(db) != 0 ? sqlite3_system_errno(db) : errno;
    Status status = SqliteError(rc, shown, "cannot open", db != nullptr ? sqlite3_errmsg(db) : nullptr, os_errno);
    sqlite3_close(db);
    return status;
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, busy_timeout_ms);
  return std::unique_ptr<SqliteConnection>(new SqliteConnection(db, path, shown));
}

SqliteConnection::~SqliteConnection() { sqlite3_close_v2(db_); }

Status SqliteConnection::Error(int rc, const std::string& what, int os_errno) const {
  const int system_errno = sqlite3_system_errno(db_) != 0 ? sqlite3_system_errno(db_) : os_errno;
  return SqliteError(rc, name_, what, sqlite3_errmsg(db_), system_errno);
}

Status SqliteConnection::Exec(const std::string& sql, const std::string& what) {
  errno = 0;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
  return rc == SQLITE_OK ? Status::Ok() : Error(rc, what, errno);
}

Result<SqliteStatement> SqliteConnection::Prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
  if (rc != SQLITE_OK) return Error(rc, "cannot prepare '" + sql.substr(0, 60) + "'");
  return SqliteStatement(this, stmt);
}

Result<int64_t> SqliteConnection::QueryInt(const std::string& sql) {
  Result<SqliteStatement> stmt = Prepare(sql);
  if (!stmt.ok()) return stmt.status();
  Result<bool> row = stmt->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::Corruption(name_ + ": '" + sql + "' returned no row");
  return stmt->ColumnInt(0);
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept : conn_(other.conn_), stmt_(other.stmt_) {
  other.stmt_ = nullptr;
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

void SqliteStatement::BindInt(int index, int64_t value) { sqlite3_bind_int64(stmt_, index, value); }
void SqliteStatement::BindDouble(int index, double value) { sqlite3_bind_double(stmt_, index, value); }
void SqliteStatement::BindText(int index, const std::string& value) {
  sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
}
void SqliteStatement::BindBlob(int index, const std::vector<uint8_t>& bytes) {
  sqlite3_bind_blob(stmt_, index, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
}

void SqliteStatement::BindNull(int index) { sqlite3_bind_null(stmt_, index); }

Result<bool> SqliteStatement::Step() {
  errno = 0;
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return conn_->Error(rc, "query failed", errno);
}

Status SqliteStatement::Run(const std::string& what) {
  errno = 0;
  const int rc = sqlite3_step(stmt_);
  const int os_errno = errno;
  sqlite3_reset(stmt_);
  if (rc == SQLITE_DONE || rc == SQLITE_ROW) return Status::Ok();
  return conn_->Error(rc, what, os_errno);
}

void SqliteStatement::Reset() { sqlite3_reset(stmt_); }

int64_t SqliteStatement::ColumnInt(int column) const { return sqlite3_column_int64(stmt_, column); }
double SqliteStatement::ColumnDouble(int column) const { return sqlite3_column_double(stmt_, column); }
std::string SqliteStatement::ColumnText(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text),
                                       static_cast<size_t>(sqlite3_column_bytes(stmt_, column)))
                         : std::string();
}
std::vector<uint8_t> SqliteStatement::ColumnBlob(int column) const {
  const auto* data = static_cast<const uint8_t*>(sqlite3_column_blob(stmt_, column));
  const auto size = static_cast<size_t>(sqlite3_column_bytes(stmt_, column));
  return data != nullptr ? std::vector<uint8_t>(data, data + size) : std::vector<uint8_t>();
}

std::span<const uint8_t> SqliteStatement::ColumnBlobView(int column) const {
  const auto* data = static_cast<const uint8_t*>(sqlite3_column_blob(stmt_, column));
  const auto size = static_cast<size_t>(sqlite3_column_bytes(stmt_, column));
  return data != nullptr ? std::span<const uint8_t>(data, size) : std::span<const uint8_t>();
}

bool SqliteStatement::ColumnIsNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }

Status BackupDatabase(const SqliteConnection& from, const SqliteConnection& to) {
  errno = 0;
  sqlite3_backup* backup = sqlite3_backup_init(to.raw(), "main", from.raw(), "main");
  if (backup == nullptr) return to.Error(sqlite3_errcode(to.raw()), "cannot start a copy of " + from.name());
  int rc = SQLITE_OK;
  for (int attempt = 0; attempt < 1000; ++attempt) {  // bounded: about 10 s of BUSY at most
    rc = sqlite3_backup_step(backup, -1);
    if (rc != SQLITE_BUSY && rc != SQLITE_LOCKED) break;
    sqlite3_sleep(10);
  }
  const int os_errno = sqlite3_system_errno(to.raw()) != 0 ? sqlite3_system_errno(to.raw()) : errno;
  sqlite3_backup_finish(backup);
  if (rc != SQLITE_DONE) return SqliteError(rc, from.name(), "copy to " + to.name() + " failed", nullptr, os_errno);
  return Status::Ok();
}

}  // namespace depthcap
