// Checking a motion database file for damage: what `depthcap db verify` reports, and
// what every change of an existing file checks first (DatabaseEditor::Begin, so
// enroll, remove, merge, import and migrate refuse a damaged database).
// Thread-safety: reentrant; each call opens its own connections.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

struct VerifyReport {
  int schema_version = 0;
  size_t motions = 0;
  size_t frames = 0;
  std::string identity;               // as stored
  std::vector<std::string> problems;  // empty: the file is sound
};

// PRAGMA integrity_check, then a full load recomputing every content hash and the
// identity. The returned Status is an error only when the file cannot be examined at
// all (missing, locked, not a database, newer schema) or is of a version this depthcap
// does not run (NotSupported: a joint model of another format or inference); damage
// found is listed in problems.
Result<VerifyReport> VerifyDatabase(const std::string& path);

// VerifyDatabase before a write: Ok when the file is sound; Corruption naming `path`
// and its problems when it is damaged ("<path>: damaged database, not changed: ...");
// otherwise VerifyDatabase's error (NotFound, Busy, NotSupported, ...).
Status CheckBeforeWrite(const std::string& path);

}  // namespace depthcap
