#include <catch2/catch.hpp>

#include <vector>

#include "lib/track/id_switches.h"

using namespace depthcap;

namespace {

TrackedUser User(int id, std::optional<size_t> matched) {
  TrackedUser u;
  u.id = id;
  u.matched = matched;
  return u;
}

TrackerFrame Frame(std::vector<TrackedUser> users) {
  TrackerFrame f;
  f.users = std::move(users);
  return f;
}

}  // namespace

TEST_CASE("id switches count a person changing users, not gaps", "[track]") {
  IdSwitchCounter c;
  const std::vector<int> two = {0, 1};  // detection 0 is person 0, 1 is person 1
  const std::vector<int> swapped = {1, 0};
  REQUIRE(c.AddFrame(two, Frame({})).ok());  // not yet announced: missed
  REQUIRE(c.AddFrame(two, Frame({User(1, 0), User(2, 1)})).ok());
  REQUIRE(c.AddFrame(swapped, Frame({User(1, 1), User(2, 0)})).ok());  // same people, order changed
  CHECK(c.switches() == 0);
  REQUIRE(c.AddFrame(two, Frame({User(1, std::nullopt), User(2, 1)})).ok());  // person 0 uncovered
  CHECK(c.switches() == 0);
  REQUIRE(c.AddFrame(two, Frame({User(1, 1), User(2, 0)})).ok());  // the ids swap: two switches
  CHECK(c.switches() == 2);
  CHECK(c.covered() == 7);
  CHECK(c.missed() == 3);
  CHECK(c.frames() == 5);
}

TEST_CASE("id switches ignore clutter and refuse a bad frame", "[track]") {
  IdSwitchCounter c;
  REQUIRE(c.AddFrame(std::vector<int>{kNoPerson, 0}, Frame({User(3, 0), User(4, 1)})).ok());
  REQUIRE(c.AddFrame(std::vector<int>{0, kNoPerson}, Frame({User(4, 0), User(3, 1)})).ok());
  CHECK(c.switches() == 0);
  CHECK(c.covered() == 2);
  const Status bad = c.AddFrame(std::vector<int>{0}, Frame({User(1, 1)}));
  CHECK(bad.code() == StatusCode::kInvalidArgument);
  CHECK_FALSE(c.AddFrame(std::vector<int>{-2}, Frame({})).ok());
  CHECK(c.frames() == 2);
}
