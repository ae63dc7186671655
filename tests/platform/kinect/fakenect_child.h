// Runs a piece of a test in a child process: fakenect (libfreenect's replay library)
// calls exit(1) on a missing dump and keeps its replay position in globals, so
// every OpenNI2 session over it runs in a fresh process of its own.
//
// The child reports "key value" lines through a pipe; the parent gets them, with the
// child's exit status, and makes the assertions. Bounded: the parent waits at most
// kChildLimitS (300 s), then kills the child.
#pragma once

#include <functional>
#include <map>
#include <string>

namespace depthcap::testing {

struct ChildReport {
  int exit_code = -1;   // the child's exit status; -1: killed or crashed
  int term_signal = 0;  // the signal that ended it (SIGKILL: over kChildLimitS)
  std::map<std::string, std::string> values;
  std::string Get(const std::string& key) const;
  long Number(const std::string& key) const;  // -1 when absent
  std::string Text() const;                   // every line, for failure messages
};

using Reporter = std::function<void(const std::string& key, const std::string& value)>;

// Forks; the child sets FAKENECT_PATH=dump (unset when empty), runs body(report) and
// exits 0. REQUIRES: OpenNI2 not initialised in this (the parent) process.
ChildReport RunInChild(const std::string& dump, const std::function<void(const Reporter&)>& body);

}  // namespace depthcap::testing
