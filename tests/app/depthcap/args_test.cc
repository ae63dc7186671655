// The command-line helpers' list parsing: comma-separated items and number lists.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "app/depthcap/args.h"

using depthcap::app::ParseNumberList;
using depthcap::app::SplitCommaList;

TEST_CASE("a comma-separated text splits into its items, empty ones kept", "[app][args]") {
  CHECK(SplitCommaList("a.bvh,b.bvh") == std::vector<std::string>{"a.bvh", "b.bvh"});
  CHECK(SplitCommaList("a,,b") == std::vector<std::string>{"a", "", "b"});
  CHECK(SplitCommaList(",") == std::vector<std::string>{"", ""});
  CHECK(SplitCommaList("") == std::vector<std::string>{""});
  CHECK(SplitCommaList("one") == std::vector<std::string>{"one"});
}

TEST_CASE("number lists take whole numbers in range and refuse anything else unchanged", "[app][args]") {
  std::set<int> s{9};
  CHECK(ParseNumberList("1,3,5,7", 1, 10, &s));
  CHECK(s == std::set<int>{1, 3, 5, 7, 9});
  CHECK(ParseNumberList("", 1, 10, &s));
  CHECK(s.size() == 5);
  for (const char* bad : {"1,,3", "1,", ",1", "x", "1,11", "0", "2.5"}) {
    INFO(bad);
    std::set<int> t{4};
    CHECK_FALSE(ParseNumberList(bad, 1, 10, &t));
    CHECK(t == std::set<int>{4});
  }
}
