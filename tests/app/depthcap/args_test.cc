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

using depthcap::app::ArgParser;

TEST_CASE("whole-number options refuse overflow and values out of their range", "[app][args]") {
  for (const char* bad : {"4294967424", "99999999999999999999", "-1", "7", "257"}) {
    INFO(bad);
    ArgParser p("db create", {"--m", bad});
    CHECK(p.IntOption("--m", 128, 8, 256) == 128);
    CHECK_FALSE(p.Finish(0, 0));
  }
  ArgParser in_range("db create", {"--m=256"});
  CHECK(in_range.IntOption("--m", 128, 8, 256) == 256);
  CHECK(in_range.Finish(0, 0));
  ArgParser int_default("x", {"--n", "2147483648"});  // one past INT_MAX: the default range refuses it
  CHECK(int_default.IntOption("--n", 3) == 3);
  CHECK_FALSE(int_default.Finish(0, 0));
}

TEST_CASE("an unknown option's value is not also counted as a positional", "[app][args]") {
  ArgParser p("db create", {"x.db", "--joint-modle", "f"});
  p.Option("--joint-model", "");
  CHECK_FALSE(p.Finish(1, 1));  // one error (unknown option); checked by db_cli_test.py
}
