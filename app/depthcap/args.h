// A small command-line parser shared by the depthcap commands.
//
//   ArgParser p("inspect", args);
//   std::string out = p.Option("--png", "");       // "--png X" or "--png=X"
//   int frame = p.IntOption("--frame", 0);
//   bool quiet = p.Flag("--quiet");
//   std::vector<std::string> pos = p.Positionals();
//   if (!p.Finish(1, 1)) return 2;   // exactly one positional; reports unknown options
//
// Errors (a missing value, a non-number, an unknown option) are collected and printed
// by Finish() as "depthcap <command>: ..." on stderr.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace depthcap::app {

class ArgParser {
 public:
  ArgParser(std::string command, std::vector<std::string> args);

  bool Flag(const std::string& name);
  std::string Option(const std::string& name, const std::string& fallback);
  long IntOption(const std::string& name, long fallback);
  double DoubleOption(const std::string& name, double fallback);
  bool Has(const std::string& name) const;
  bool HelpRequested() const;

  // Arguments that are not options, in order (call after all options are taken).
  std::vector<std::string> Positionals() const;

  // Prints collected errors; false when there were any, when an unknown option is
  // left, or when the number of positionals is outside [min_pos, max_pos].
  bool Finish(size_t min_pos, size_t max_pos);

  void Error(const std::string& message);

 private:
  std::string command_;
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::vector<std::string> errors_;
};

// The items of a comma-separated text, in order, empty ones kept ("a,,b" -> "a", "",
// "b"; "" -> one empty item).
std::vector<std::string> SplitCommaList(const std::string& text);

// Adds a comma-separated list of whole numbers in [min, max] ("1,3,5,7") to *out.
// An empty text is an empty list (true). False, with *out unchanged, on an empty
// item, a non-number or a value out of range.
bool ParseNumberList(const std::string& text, int min, int max, std::set<int>* out);

}  // namespace depthcap::app
