// `sgfpt fuzzy eval FILE.fll|FILE.fis (--at X… | --grid LO HI N | --fld DATASET.fld) [--engine
// compiled|fuzzylite]`: what sgfpt computes for a fuzzy file, loaded as a descriptor's
// {"file": …} loads it (docs/cli.md), as CSV on stdout.
#include "cmd_fuzzy_eval.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include <sgfpt/fuzzy_io/fuzzy_eval.hpp>
#include <sgfpt/io/model_files.hpp>

namespace sgfpt::cli {

namespace {

// Both NaN is agreement (no rule fires in either): 0; one NaN alone: nan.
double eval_difference(double y, double expected) {
  if (std::isnan(y) && std::isnan(expected)) return 0.0;
  return y - expected;
}

}  // namespace

CLI::App* add_fuzzy_eval(CLI::App& fuzzy, FuzzyEvalOptions& o) {
  CLI::App* ev = fuzzy.add_subcommand(
      "eval", "print x,y of a .fll/.fis file as CSV, evaluated as a descriptor's {\"file\": ...} "
              "evaluates it; with --fld also the dataset's expected y and the difference");
  ev->add_option("file", o.file, "fuzzylite .fll or MATLAB .fis file (one input, one output)")->required();
  CLI::Option* at = ev->add_option("--at", o.at, "the inputs X [X ...]");
  CLI::Option* grid = ev->add_option("--grid", o.grid, "LO HI N: N evenly spaced inputs from LO to HI")->expected(3);
  CLI::Option* fld = ev->add_option("--fld", o.fld, "fuzzylite dataset: its first two columns are input and expected output");
  at->excludes(grid)->excludes(fld);
  grid->excludes(fld);
  ev->add_option("--engine", o.engine, "force the compiled evaluator or fuzzylite's Engine (default: the descriptor's choice)")
      ->check(CLI::IsMember({"compiled", "fuzzylite"}));
  return ev;
}

int run_fuzzy_eval(const FuzzyEvalOptions& o) {
  if (o.at.empty() && o.grid.empty() && o.fld.empty()) {
    fmt::print(stderr, "error: fuzzy eval: give --at X [X ...], --grid LO HI N or --fld DATASET.fld\n");
    return kExitBadInput;
  }
  std::vector<double> xs = o.at;
  if (!o.grid.empty()) {
    const double lo = o.grid[0], hi = o.grid[1], n = o.grid[2];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi) || !(n >= 1 && n <= 1e7) ||
        n != std::floor(n) || (n == 1 && lo != hi)) {
      fmt::print(stderr, "error: --grid {} {} {}: expected finite LO <= HI and a whole N in "
                         "[2, 1e7] (N = 1 with LO = HI)\n", lo, hi, n);
      return kExitBadInput;
    }
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t i = 0; i < count; ++i)
      xs.push_back(count == 1 ? lo : i + 1 == count ? hi : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(count - 1));
  }
  try {
    const io::FuzzyFileText f = io::read_fuzzy_file(o.file);
    const fuzzy_io::EvalPath path = o.engine == "compiled"    ? fuzzy_io::EvalPath::compiled
                                    : o.engine == "fuzzylite" ? fuzzy_io::EvalPath::fuzzylite
                                                              : fuzzy_io::EvalPath::automatic;
    const std::function<double(double)> y = fuzzy_io::fuzzy_evaluator(f.text, f.format, o.file, path);
    std::string csv;
    if (!o.fld.empty()) {
      csv = "x,y,expected,difference\n";
      for (const fuzzy_io::DatasetRow& r : io::read_fuzzy_dataset(o.fld)) {
        const double v = y(r.x);
        csv += fmt::format("{},{},{},{}\n", fuzzy_io::shortest(r.x), fuzzy_io::shortest(v),
                           fuzzy_io::shortest(r.y), fuzzy_io::shortest(eval_difference(v, r.y)));
      }
    } else {
      csv = "x,y\n";
      for (const double x : xs) csv += fmt::format("{},{}\n", fuzzy_io::shortest(x), fuzzy_io::shortest(y(x)));
    }
    std::fwrite(csv.data(), 1, csv.size(), stdout);  // all or nothing: no partial CSV after an error
  } catch (const fuzzy_io::FuzzyFileError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace sgfpt::cli
