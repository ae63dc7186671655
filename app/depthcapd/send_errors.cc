#include "app/depthcapd/send_errors.h"

#include <cmath>

namespace depthcap::daemon {

std::string SendErrorLog::Failed(const std::string& target, const Status& error, Clock::time_point now) {
  const auto [it, first] = targets_.try_emplace(target);
  Target& t = it->second;
  if (first || (t.pending == 0 && now - t.last_line >= period_)) {
    t.last_line = now;
    const long seconds = std::lround(std::chrono::duration<double>(period_).count());
    return "target " + target + ": send failed: " + error.ToString() + " (further send errors to it: one summary per " +
           std::to_string(seconds) + " s)";
  }
  ++t.pending;
  t.last_error = error.ToString();
  return "";
}

std::string SendErrorLog::Summary(const std::string& name, Target* t, Clock::time_point now) const {
  const long seconds = std::lround(std::chrono::duration<double>(now - t->last_line).count());
  std::string line = "target " + name + ": " + std::to_string(t->pending) + " more send error" +
                     (t->pending == 1 ? "" : "s") + " in the last " + std::to_string(seconds) +
                     " s; the last: " + t->last_error;
  t->pending = 0;
  t->last_line = now;
  return line;
}

std::vector<std::string> SendErrorLog::Due(Clock::time_point now) {
  std::vector<std::string> out;
  for (auto& [name, t] : targets_) {
    if (t.pending > 0 && now - t.last_line >= period_) out.push_back(Summary(name, &t, now));
  }
  return out;
}

std::vector<std::string> SendErrorLog::Flush(Clock::time_point now) {
  std::vector<std::string> out;
  for (auto& [name, t] : targets_) {
    if (t.pending > 0) out.push_back(Summary(name, &t, now));
  }
  return out;
}

}  // namespace depthcap::daemon
