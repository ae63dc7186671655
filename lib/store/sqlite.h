// A thin RAII layer over the SQLite C API, used only inside lib/store. SqliteError()
// is the one place where an SQLite result code becomes a Status:
//   BUSY, LOCKED -> Busy; CORRUPT, NOTADB -> Corruption; CANTOPEN -> NotFound;
//   CONSTRAINT, MISMATCH, RANGE -> InvalidArgument; everything else -> IOError.
// Messages read "<file>: <what>: <SQLite's reason>", then the system's reason when
// the OS failed ("disk I/O error (No space left on device)"); FULL says "no space
// left on device".
//
// Thread-safety: a connection and its statements belong to one thread at a time.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "lib/core/status.h"

struct sqlite3;
struct sqlite3_stmt;

namespace depthcap {

// `system_errno`: sqlite3_system_errno() after the failure, 0 when not known.
Status SqliteError(int rc, const std::string& file, const std::string& what, const char* reason, int system_errno = 0);

enum class OpenMode {
  kReadOnly,   // the file must exist; nothing is written
  kReadWrite,  // the file must exist
  kCreate,     // created when missing
};

class SqliteStatement;

class SqliteConnection {
 public:
  // Opens `path`. NotFound when it is missing (kReadOnly, kReadWrite), InvalidArgument
  // "<path>: is a folder, not a database file" when it is a folder. Waits at most
  // `busy_timeout_ms` for another connection's lock before reporting Busy. Messages
  // name `name`, or `path` when it is empty (a writer's temporary copy is named by
  // the database the user gave).
  static Result<std::unique_ptr<SqliteConnection>> Open(const std::string& path, OpenMode mode,
                                                        int busy_timeout_ms = 250, const std::string& name = "");
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  // Runs one or more statements that return no rows; `what` describes them for errors.
  Status Exec(const std::string& sql, const std::string& what);
  Result<SqliteStatement> Prepare(const std::string& sql);
  // A single integer from a one-row query ("PRAGMA user_version").
  Result<int64_t> QueryInt(const std::string& sql);
  // The Status for result code `rc` of the last call on this connection; `os_errno`:
  // errno after that call, the system's reason when SQLite recorded none.
  Status Error(int rc, const std::string& what, int os_errno = 0) const;

  const std::string& path() const { return path_; }
  // The file messages name (Open's `name`).
  const std::string& name() const { return name_; }
  sqlite3* raw() const { return db_; }

 private:
  SqliteConnection(sqlite3* db, std::string path, std::string name)
      : db_(db), path_(std::move(path)), name_(std::move(name)) {}
  sqlite3* db_;
  std::string path_;
  std::string name_;
};

// A prepared statement. Bind indices are 1-based, column indices 0-based.
class SqliteStatement {
 public:
  SqliteStatement(const SqliteConnection* conn, sqlite3_stmt* stmt) : conn_(conn), stmt_(stmt) {}
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&&) = delete;
  ~SqliteStatement();

  void BindInt(int index, int64_t value);
  void BindDouble(int index, double value);
  void BindText(int index, const std::string& value);
  void BindBlob(int index, const std::vector<uint8_t>& bytes);
  void BindNull(int index);

  // true: a row is ready; false: done. Errors name the connection's file.
  Result<bool> Step();
  // Step() expecting no row (INSERT, UPDATE, DELETE), then Reset().
  Status Run(const std::string& what);
  void Reset();

  int64_t ColumnInt(int column) const;
  double ColumnDouble(int column) const;
  std::string ColumnText(int column) const;
  std::vector<uint8_t> ColumnBlob(int column) const;
  // The same bytes without a copy: valid until the next Step(), Reset() or the
  // statement's end. Empty for NULL and for an empty BLOB.
  std::span<const uint8_t> ColumnBlobView(int column) const;
  bool ColumnIsNull(int column) const;

 private:
  const SqliteConnection* conn_;
  sqlite3_stmt* stmt_;
};

// Copies the whole database `from` into `to` with SQLite's online backup API: a
// consistent copy even while other connections read `from`.
Status BackupDatabase(const SqliteConnection& from, const SqliteConnection& to);

}  // namespace depthcap
