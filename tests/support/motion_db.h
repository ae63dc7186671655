// SQLite motion databases for the store and daemon tests: written from generated
// motions (motions.h) through DatabaseEditor, and changed behind the store's back, as
// another program or damage would. Header-only; any failure stops the test (REQUIRE).
#pragma once

#include <sqlite3.h>
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "lib/store/write.h"

namespace depthcap::testing {

// A new database at `path` holding `motions`, in that order; returns `path`.
inline std::string WriteDatabase(const std::string& path, const std::vector<Motion>& motions,
                                 const DescriptorParams& params = {}) {
  auto editor = DatabaseEditor::BeginNew(path, params);
  REQUIRE(editor.ok());
  for (const Motion& m : motions) REQUIRE((*editor)->PutMotion(m).ok());
  REQUIRE((*editor)->Commit().ok());
  return path;
}

// Runs `sql` on the file through a connection of its own; with changes >= 0 it must
// change exactly that many rows.
inline void ExecSql(const std::string& path, const std::string& sql, int changes = -1) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  if (changes >= 0) REQUIRE(sqlite3_changes(db) == changes);
  sqlite3_close(db);
}

// The first column of the first row `sql` gives, as an integer (the query must give a row).
inline int64_t QueryInt(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(stmt) == SQLITE_ROW);
  const int64_t value = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return value;
}

}  // namespace depthcap::testing
