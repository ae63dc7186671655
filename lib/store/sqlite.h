// A thin RAII layer over the SQLite C API, used only inside lib/store. SqliteError()
// is the one place where an SQLite result code becomes a Status:
//   BUSY, LOCKED -> Busy; CORRUPT, NOTADB -> Corruption; CANTOPEN -> NotFound;
//   CONSTRAINT, MISMATCH, RANGE -> InvalidArgument; everything else -> IOError.
// Messages read "<file>: <what>: <SQLite's reason>".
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

Status SqliteError(int rc, const std::string& file, const std::string& what, const char* reason);

enum class OpenMode {
  kReadOnly,   // the file must exist; nothing is written
  kReadWrite,  // the file must exist
  kCreate,     // created when missing
};

class SqliteStatement;

class SqliteConnection {
 public:
  // Opens `path`. NotFound when it is missing (kReadOnly, kReadWrite). Waits at most
  // `busy_timeout_ms` for another connection's lock before reporting Busy.
  static Result<std::unique_ptr<SqliteConnection>> Open(const std::string& path, OpenMode mode,
                                                        int busy_timeout_ms = 250);
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  // Runs one or more statements that return no rows; `what` describes them for errors.
  Status Exec(const std::string& sql, const std::string& what);
  Result<SqliteStatement> Prepare(const std::string& sql);
  // A single integer from a one-row query ("PRAGMA user_version").
  Result<int64_t> QueryInt(const std::string& sql);
  // The Status for result code `rc` of the last call on this connection.
  Status Error(int rc, const std::string& what) const;

  const std::string& path() const { return path_; }
  sqlite3* raw() const { return db_; }

 private:
  SqliteConnection(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_;
  std::string path_;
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
