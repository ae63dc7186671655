#include "lib/track/id_switches.h"

#include <set>
#include <string>

namespace depthcap {
namespace {

Status CheckFrame(std::span<const int> truth_person, const TrackerFrame& frame) {
  for (size_t i = 0; i < truth_person.size(); ++i) {
    if (truth_person[i] < kNoPerson) {
      return Status::InvalidArgument("id switches: detection " + std::to_string(i) + ": person index " +
                                     std::to_string(truth_person[i]) + " (kNoPerson is -1)");
    }
  }
  for (const TrackedUser& u : frame.users) {
    if (u.matched && *u.matched >= truth_person.size()) {
      return Status::InvalidArgument("id switches: user " + std::to_string(u.id) + " matched detection " +
                                     std::to_string(*u.matched) + " of " + std::to_string(truth_person.size()));
    }
  }
  return Status::Ok();
}

}  // namespace

Status IdSwitchCounter::AddFrame(std::span<const int> truth_person, const TrackerFrame& frame) {
  DEPTHCAP_RETURN_IF_ERROR(CheckFrame(truth_person, frame));
  std::map<int, int> user_of_person;  // this frame's, lowest id
  for (const TrackedUser& u : frame.users) {
    if (!u.matched) continue;
    const int person = truth_person[*u.matched];
    if (person == kNoPerson) continue;
    auto [it, added] = user_of_person.emplace(person, u.id);
    if (!added && u.id < it->second) it->second = u.id;
  }
  std::set<int> seen;  // persons with a detection this frame
  for (int p : truth_person) {
    if (p != kNoPerson) seen.insert(p);
  }
  for (int person : seen) {
    const auto it = user_of_person.find(person);
    if (it == user_of_person.end()) {
      ++missed_;
      continue;
    }
    ++covered_;
    auto [last, first] = last_user_.emplace(person, it->second);
    if (!first && last->second != it->second) ++switches_;
    last->second = it->second;
  }
  ++frames_;
  return Status::Ok();
}

}  // namespace depthcap
