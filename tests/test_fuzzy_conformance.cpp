// Issue 21: sgfpt's fuzzy evaluators against fuzzylite's own example datasets (Debian's fuzzylite
// package, /usr/share/doc/fuzzylite/examples), values nobody here wrote, and the compiled
// evaluator against fuzzylite's Engine on a dense grid. The measured maxima are printed; the
// table in docs/model.md §5.1 is copied from this output.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fl/Headers.h>
#include <fmt/format.h>

#include <sgfpt/fuzzy_io/fuzzy_eval.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/io/model_files.hpp>

namespace {

namespace fs = std::filesystem;
using namespace sgfpt;
using fuzzy_io::EvalPath;

const fs::path kExamples = "/usr/share/doc/fuzzylite/examples";

struct Example {
  std::string name;  // relative to kExamples, without extension
  fs::path fll, fld;
};

// Every .fll with a .fld beside it whose system has one input and one output.
std::vector<Example> one_input_examples() {
  std::vector<Example> found;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(kExamples)) {
    if (e.path().extension() != ".fll") continue;
    fs::path fld = e.path();
    fld.replace_extension(".fld");
    if (!fs::exists(fld)) continue;
    const io::FuzzyFileText f = io::read_fuzzy_file(e.path());
    std::unique_ptr<fl::Engine> engine;
    try {
      fl::fuzzylite::setLogging(false);
      engine.reset(fl::FllImporter().fromString(f.text));
    } catch (const std::exception&) {
      continue;
    }
    if (engine->numberOfInputVariables() != 1 || engine->numberOfOutputVariables() != 1) continue;
    std::string name = fs::relative(e.path(), kExamples).replace_extension().string();
    found.push_back({name, e.path(), fld});
  }
  std::sort(found.begin(), found.end(), [](const Example& a, const Example& b) { return a.name < b.name; });
  return found;
}

// Largest |y - expected| over the dataset; fails on a value outside 1e-9 + 1e-8·|expected| or
// a NaN on one side only.
double max_difference(const Example& ex, const std::function<double(double)>& y, const char* path) {
  double worst = 0.0;
  std::size_t bad = 0;
  for (const fuzzy_io::DatasetRow& r : io::read_fuzzy_dataset(ex.fld)) {
    const double v = y(r.x);
    if (std::isnan(r.y) || std::isnan(v)) {
      if (std::isnan(r.y) != std::isnan(v) && bad++ < 5)
        ADD_FAILURE() << ex.name << " (" << path << ") at x = " << r.x << ": " << v
                      << ", fuzzylite's dataset " << r.y;
      continue;
    }
    const double d = std::abs(v - r.y);
    worst = std::max(worst, d);
    if (d > 1e-9 + 1e-8 * std::abs(r.y) && bad++ < 5)
      ADD_FAILURE() << ex.name << " (" << path << ") at x = " << r.x << ": " << v
                    << ", fuzzylite's dataset " << r.y << ", difference " << d;
  }
  return worst;
}

class FuzzyConformance : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(kExamples))
      GTEST_SKIP() << kExamples << " is absent: install Debian's fuzzylite package "
                                   "(scripts/install-deps.sh) for these tests";
  }
};

// The six one-input, one-output examples with a dataset that fuzzylite 6 ships are all found.
TEST_F(FuzzyConformance, FindsTheOneInputExamples) {
  std::set<std::string> names;
  for (const Example& e : one_input_examples()) names.insert(e.name);
  for (const char* expected : {"takagi-sugeno/SimpleDimmer", "takagi-sugeno/ObstacleAvoidance",
                               "takagi-sugeno/octave/cubic_approximator", "mamdani/SimpleDimmer",
                               "mamdani/AllTerms", "mamdani/ObstacleAvoidance"})
    EXPECT_TRUE(names.count(expected)) << expected;
}

// sgfpt's output equals fuzzylite's datasets, by the descriptor's path and by the Engine path
// (and by the compiled evaluator wherever it applies).
TEST_F(FuzzyConformance, DatasetsAreReproduced) {
  for (const Example& ex : one_input_examples()) {
    const io::FuzzyFileText f = io::read_fuzzy_file(ex.fll);
    const std::string path = fuzzy_io::automatic_path(f.text, f.format, ex.fll.string());
    const double engine = max_difference(
        ex, fuzzy_io::fuzzy_evaluator(f.text, f.format, ex.fll.string(), EvalPath::fuzzylite), "fuzzylite");
    std::string line = "| " + ex.name + ".fll | " + path + " | ";
    if (path == "compiled") {
      const double compiled = max_difference(
          ex, fuzzy_io::fuzzy_evaluator(f.text, f.format, ex.fll.string(), EvalPath::compiled), "compiled");
      line += fmt::format("{:.3g} | {:.3g} |", compiled, engine);
    } else {
      line += fmt::format("— | {:.3g} | {}", engine,
                          fuzzy_io::fuzzy_system_from_text(f.text, f.format, ex.fll.string())->not_compiled_because);
    }
    std::printf("conformance %s\n", line.c_str());
  }
}

// The compiled evaluator equals fuzzylite's Engine bit for bit on a dense grid of each compiled
// example, beyond the input range on both sides too (lock-range, no rule firing).
TEST_F(FuzzyConformance, CompiledEqualsTheEngineBitForBit) {
  std::size_t compiled_examples = 0;
  for (const Example& ex : one_input_examples()) {
    const io::FuzzyFileText f = io::read_fuzzy_file(ex.fll);
    if (fuzzy_io::automatic_path(f.text, f.format, ex.fll.string()) != "compiled") continue;
    ++compiled_examples;
    const auto ours = fuzzy_io::fuzzy_evaluator(f.text, f.format, ex.fll.string(), EvalPath::compiled);
    const auto theirs = fuzzy_io::fuzzy_evaluator(f.text, f.format, ex.fll.string(), EvalPath::fuzzylite);
    const auto system = fuzzy_io::fuzzy_system_from_text(f.text, f.format, ex.fll.string());
    const double lo = system->input_range[0], hi = system->input_range[1], span = hi - lo;
    constexpr int n = 200000;
    std::size_t differ = 0;
    double worst = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double x = lo - 0.1 * span + 1.2 * span * i / n;
      const double a = ours(x), b = theirs(x);
      if (std::isnan(a) && std::isnan(b)) continue;
      if (a != b) {
        ++differ;
        worst = std::max(worst, std::abs(a - b));
        if (differ <= 3) ADD_FAILURE() << ex.name << " at x = " << x << ": compiled " << a << ", Engine " << b;
      }
    }
    std::printf("bit-for-bit %s: %zu of %d grid points differ (largest %.3g)\n", ex.name.c_str(),
                differ, n + 1, worst);
  }
  // SimpleDimmer and cubic_approximator; ObstacleAvoidance's Ramp terms take the Engine path.
  EXPECT_GE(compiled_examples, 2u);
}

}  // namespace
