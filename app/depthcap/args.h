// A small command-line parser shared by the depthcap commands.
//
//   ArgParser p("inspect", args);
//   std::string out = p.Option("--png", "");       // "--png X" or "--png=X"
//   int frame = p.IntOption("--frame", 0, 0, 100000);  // a whole number in 0..100000
//   bool quiet = p.Flag("--quiet");
//   std::vector<std::string> pos = p.Positionals();
//   if (!p.Finish(1, 1)) return 2;   // exactly one positional; reports unknown options
//
// Errors (a missing value, a non-number, a number out of range, an unknown option) are
// collected and printed by Finish() as "depthcap <command>: ..." on stderr. An unknown
// option is named with the closest option the command asked for ("did you mean
// '--both-signs'?").
#pragma once

#include <climits>
#include <set>
#include <string>
#include <vector>

namespace depthcap::app {

class ArgParser {
 public:
  ArgParser(std::string command, std::vector<std::string> args);

  bool Flag(const std::string& name);
  std::string Option(const std::string& name, const std::string& fallback);
  // A whole number in [min, max] (by default any int): `fallback` when the option is
  // absent; an error naming the option, and `fallback`, for a non-number or a value
  // out of range, overflow included ("--m: 4294967424 is out of range (8..256)").
  long IntOption(const std::string& name, long fallback, long min = INT_MIN, long max = INT_MAX);
  double DoubleOption(const std::string& name, double fallback);
  bool Has(const std::string& name) const;
  bool HelpRequested() const;

  // Arguments that are not options, in order (call after all options are taken).
  std::vector<std::string> Positionals() const;

  // Prints collected errors; false when there were any, when an unknown option is
  // left, or when the number of positionals is outside [min_pos, max_pos]. An unknown
  // option is reported once, with a suggestion, and the positional count is then not
  // checked (the unknown option's value would count as one).
  bool Finish(size_t min_pos, size_t max_pos);

  void Error(const std::string& message);

 private:
  std::string command_;
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::vector<std::string> errors_;
  // "unknown option '--x'; did you mean '--y'? (see ...)" for the argument `arg`.
  std::string UnknownOption(const std::string& arg) const;

  mutable std::vector<std::string> known_;  // every option name asked for, for suggestions
};

// The items of a comma-separated text, in order, empty ones kept ("a,,b" -> "a", "",
// "b"; "" -> one empty item).
std::vector<std::string> SplitCommaList(const std::string& text);

// Adds a comma-separated list of whole numbers in [min, max] ("1,3,5,7") to *out.
// An empty text is an empty list (true). False, with *out unchanged, on an empty
// item, a non-number or a value out of range.
bool ParseNumberList(const std::string& text, int min, int max, std::set<int>* out);

}  // namespace depthcap::app
