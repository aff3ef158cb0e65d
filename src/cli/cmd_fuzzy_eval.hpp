// `sgfpt fuzzy eval` (cmd_fuzzy_eval.cpp), registered beside `fuzzy export` in cmd_fuzzy.cpp.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace sgfpt::cli {

struct FuzzyEvalOptions {
  std::string file, fld, engine;
  std::vector<std::string> at;  // --at's values in command-line order, as written
  std::vector<std::string> grid;
  bool at_given = false;
  std::string stray;  // a value like -inf given without --at before it
};

// Adds `eval` and its options to the `fuzzy` subcommand.
CLI::App* add_fuzzy_eval(CLI::App& fuzzy, FuzzyEvalOptions& o);

// Prints x,y (or x,y,expected,difference with --fld) as CSV on stdout.
int run_fuzzy_eval(const FuzzyEvalOptions& o);

}  // namespace sgfpt::cli
