// `sgfpt fuzzy eval FILE.fll|FILE.fis (--at X… | --grid LO HI N | --fld DATASET.fld) [--engine
// compiled|fuzzylite]`: what sgfpt computes for a fuzzy file, loaded as a descriptor's
// {"file": …} loads it (docs/cli.md), as CSV on stdout.
#include "cmd_fuzzy_eval.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include <sgfpt/fuzzy_io/fuzzy_eval.hpp>
#include <sgfpt/io/model_files.hpp>
#include <sgfpt/io/printable.hpp>

namespace sgfpt::cli {

namespace {

// Both NaN is agreement (no rule fires in either): 0; one NaN alone: nan.
double eval_difference(double y, double expected) {
  if (std::isnan(y) && std::isnan(expected)) return 0.0;
  return y - expected;
}

// A value of --at or --grid: a number as strtod reads it (inf, -inf, nan included); "" when it
// is one, else what is wrong. A finite number too large for a double is refused, not read as
// ±inf; one too small becomes the nearest subnormal or 0, as strtod rounds it.
std::string read_value(const std::string& text, double& out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return "expected a number";
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return "expected a number";
  if (errno == ERANGE && std::isinf(out))
    return "out of the range of a double (magnitude above 1.7976931348623157e308)";
  return "";
}

// x_i of N evenly spaced points from lo to hi, both exact. hi − lo may overflow (LO = −1e308,
// HI = 1e308): then std::lerp, which never does; otherwise lo + (hi − lo)·i/(N − 1), as before.
double grid_point(double lo, double hi, std::size_t i, std::size_t count) {
  if (count == 1) return lo;
  if (i + 1 == count) return hi;
  const double t = static_cast<double>(i) / static_cast<double>(count - 1);
  if (!std::isfinite(hi - lo)) return std::lerp(lo, hi, t);
  return lo + (hi - lo) * t;
}

}  // namespace

CLI::App* add_fuzzy_eval(CLI::App& fuzzy, FuzzyEvalOptions& o) {
  CLI::App* ev = fuzzy.add_subcommand(
      "eval", "print x,y of a .fll/.fis file as CSV, evaluated as a descriptor's {\"file\": ...} "
              "evaluates it; with --fld also the dataset's expected y and the difference");
  ev->add_option("file", o.file, "fuzzylite .fll or MATLAB .fis file (one input, one output)")->required();
  // --at's values are collected as each occurrence is parsed, so that they keep their order
  // with those of the hidden options below.
  CLI::Option* at = ev->add_option(
      "--at",
      [&o](const std::vector<std::string>& values) {
        o.at_given = true;
        o.at.insert(o.at.end(), values.begin(), values.end());
        return true;
      },
      "the inputs X [X ...] (numbers; inf, -inf and nan too)");
  at->type_name("X")->expected(1, -1)->allow_extra_args()->trigger_on_parse();
  // CLI11 reads an argument of '-' and a letter (-inf, -nan) as short options, ending --at's
  // list. Hidden options -i, -I, -n, -N take such a word back as a value: "-inf" is option -i
  // with "nf" attached; the values after it continue the list.
  for (const char* name : {"-i", "-I", "-n", "-N"}) {
    ev->add_option(
          name,
          [&o, prefix = std::string(name)](const std::vector<std::string>& values) {
            for (std::size_t i = 0; i < values.size(); ++i) {
              const std::string v = i == 0 ? prefix + values[i] : values[i];
              if (!o.at_given && o.stray.empty()) o.stray = v;
              o.at.push_back(v);
            }
            return true;
          },
          "")
        ->group("")
        ->expected(1, -1)
        ->allow_extra_args()
        ->trigger_on_parse();
  }
  CLI::Option* grid = ev->add_option("--grid", o.grid, "LO HI N: N evenly spaced inputs from LO to HI")->expected(3)->type_name("NUMBER");
  CLI::Option* fld = ev->add_option("--fld", o.fld, "fuzzylite dataset: its first two columns are input and expected output");
  at->excludes(grid)->excludes(fld);
  grid->excludes(fld);
  ev->add_option("--engine", o.engine, "force the compiled evaluator or fuzzylite's Engine (default: the descriptor's choice)")
      ->check(CLI::IsMember({"compiled", "fuzzylite"}));
  return ev;
}

int run_fuzzy_eval(const FuzzyEvalOptions& o) {
  if (!o.stray.empty()) {
    fmt::print(stderr, "error: fuzzy eval: {} is not an option; to evaluate at it, give it after "
                       "--at (--at {})\n", io::printable(o.stray), io::printable(o.stray));
    return kExitBadInput;
  }
  if (o.at.empty() && o.grid.empty() && o.fld.empty()) {
    fmt::print(stderr, "error: fuzzy eval: give --at X [X ...], --grid LO HI N or --fld DATASET.fld\n");
    return kExitBadInput;
  }
  std::vector<double> xs;
  for (const std::string& text : o.at) {
    double x = 0.0;
    if (const std::string why = read_value(text, x); !why.empty()) {
      fmt::print(stderr, "error: --at {}: {}\n", io::printable(text), why);
      return kExitBadInput;
    }
    xs.push_back(x);
  }
  if (!o.grid.empty()) {
    double v[3] = {};
    for (int i = 0; i < 3; ++i) {
      if (const std::string why = read_value(o.grid[static_cast<std::size_t>(i)], v[i]); !why.empty()) {
        fmt::print(stderr, "error: --grid {}: {}\n", io::printable(o.grid[static_cast<std::size_t>(i)]), why);
        return kExitBadInput;
      }
    }
    const double lo = v[0], hi = v[1], n = v[2];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi) || !(n >= 1 && n <= 1e7) ||
        n != std::floor(n) || (n == 1 && lo != hi)) {
      fmt::print(stderr, "error: --grid {} {} {}: expected finite LO <= HI and a whole N in "
                         "[2, 1e7] (N = 1 with LO = HI)\n", lo, hi, n);
      return kExitBadInput;
    }
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t i = 0; i < count; ++i) xs.push_back(grid_point(lo, hi, i, count));
  }
  try {
    std::string csv;
    io::fuzzy_file_work([&](const std::atomic<bool>* stop) {
      const io::FuzzyFileText f = io::read_fuzzy_file(o.file);
      const fuzzy_io::EvalPath path = o.engine == "compiled"    ? fuzzy_io::EvalPath::compiled
                                      : o.engine == "fuzzylite" ? fuzzy_io::EvalPath::fuzzylite
                                                                : fuzzy_io::EvalPath::automatic;
      const std::function<double(double)> y =
          fuzzy_io::fuzzy_evaluator(f.text, f.format, o.file, path, stop);
      const auto poll = [stop] {  // an Engine-path evaluation of a big system is slow too
        if (stop->load(std::memory_order_relaxed))
          throw fuzzy_io::FuzzyLoadStopped("evaluating the fuzzy system stopped");
      };
      if (!o.fld.empty()) {
        csv = "x,y,expected,difference\n";
        for (const fuzzy_io::DatasetRow& r : io::read_fuzzy_dataset(o.fld)) {
          poll();
          const double v = y(r.x);
          csv += fmt::format("{},{},{},{}\n", fuzzy_io::shortest(r.x), fuzzy_io::shortest(v),
                             fuzzy_io::shortest(r.y), fuzzy_io::shortest(eval_difference(v, r.y)));
        }
      } else {
        csv = "x,y\n";
        for (const double x : xs) {
          poll();
          csv += fmt::format("{},{}\n", fuzzy_io::shortest(x), fuzzy_io::shortest(y(x)));
        }
      }
    });
    std::fwrite(csv.data(), 1, csv.size(), stdout);  // all or nothing: no partial CSV after an error
  } catch (const fuzzy_io::FuzzyFileError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace sgfpt::cli
