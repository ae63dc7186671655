// A progress line for long commands: "eval-skeleton  [=====>     ] 120/441  a03_s02_e01"
// on stderr, redrawn in place, at most 10 times a second. Silent when stderr is not a
// terminal (a pipe, a log, systemd's journal), so scripts see only real output.
//
// Thread-safety: one thread at a time.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace depthcap {

class Progress {
 public:
  Progress(std::string label, size_t total);
  ~Progress();  // ends the line

  // Marks `done` of `total` finished; `what` names the item in hand.
  void Update(size_t done, const std::string& what = "");
  void Finish();

  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  size_t total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace depthcap
