// Issue 21: `sgfpt fuzzy eval` end to end — its CSV, --fld against fuzzylite's dataset, the
// forced paths, and exit 2 with a message for bad input.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_test_util.hpp"
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/io/model_files.hpp>

namespace {

namespace fs = std::filesystem;
using namespace sgfpt;

const fs::path kSource = SGFPT_SOURCE_DIR;
const fs::path kExamples = "/usr/share/doc/fuzzylite/examples";

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// The shared scratch fixture; the last command's output kept for out() and err().
class FuzzyEvalCli : public cli_test::ScratchTest {
 protected:
  int sgfpt(const std::string& args) {
    last_ = ScratchTest::sgfpt(args);
    return last_.status;
  }
  std::string out() const { return last_.out; }
  std::string err() const { return last_.err; }
  cli_test::Result last_;
};

// --at and --grid print x,y with y the descriptor's evaluator's value, read back exactly.
TEST_F(FuzzyEvalCli, AtAndGridPrintTheDescriptorsValues) {
  const fs::path file = kSource / "experiments/fuzzy/mu_s.fll";
  const auto system = io::load_fuzzy_system(file);
  ASSERT_TRUE(system->compiled);
  ASSERT_EQ(sgfpt("fuzzy eval '" + file.string() + "' --at -1.25 0 0.1 3"), 0) << err();
  auto rows = csv_rows(out());
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y"}));
  const double xs[] = {-1.25, 0, 0.1, 3};
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(rows[i + 1].size(), 2u);
    EXPECT_EQ(std::stod(rows[i + 1][0]), xs[i]);
    EXPECT_EQ(std::stod(rows[i + 1][1]), (*system->compiled)(xs[i])) << "x = " << xs[i];
  }
  ASSERT_EQ(sgfpt("fuzzy eval '" + file.string() + "' --grid -2 2 5 --engine fuzzylite"), 0) << err();
  rows = csv_rows(out());
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[1][0], "-2");
  EXPECT_EQ(rows[3][0], "0");
  EXPECT_EQ(rows[5][0], "2");
}

// --fld: x,y,expected,difference, with y within the conformance tolerance of the dataset and NaN
// where fuzzylite's dataset has NaN (no rule fires at Ambient 0 in SimpleDimmer).
TEST_F(FuzzyEvalCli, FldComparesWithFuzzylitesDataset) {
  if (!fs::is_directory(kExamples)) GTEST_SKIP() << kExamples << " is absent (Debian's fuzzylite package)";
  for (const std::string engine : {"", " --engine fuzzylite", " --engine compiled"}) {
    const fs::path base = kExamples / "takagi-sugeno/SimpleDimmer";
    ASSERT_EQ(sgfpt("fuzzy eval '" + base.string() + ".fll' --fld '" + base.string() + ".fld'" + engine), 0) << err();
    const auto rows = csv_rows(out());
    ASSERT_EQ(rows.size(), 1025u) << engine;
    EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y", "expected", "difference"}));
    EXPECT_EQ(rows[1][1], "nan");
    EXPECT_EQ(rows[1][2], "nan");
    for (std::size_t i = 2; i < rows.size(); ++i) {
      const double y = std::stod(rows[i][1]), expected = std::stod(rows[i][2]);
      if (std::isnan(expected)) {  // no rule fires in either: agreement, difference 0
        EXPECT_EQ(rows[i][1], "nan") << engine << " row " << i;
        EXPECT_EQ(rows[i][3], "0") << engine << " row " << i;
        continue;
      }
      EXPECT_LE(std::abs(y - expected), 1e-9 + 1e-8 * std::abs(expected)) << engine << " row " << i;
      EXPECT_EQ(std::stod(rows[i][3]), y - expected);
    }
  }
}

// Bad input: exit 2, a message naming what is wrong, nothing on stdout.
TEST_F(FuzzyEvalCli, BadInputExitsTwo) {
  const fs::path good = kSource / "experiments/fuzzy/mu_s.fll";
  std::ofstream(dir_ / "two.fll") << "Engine: e\nInputVariable: a\n  range: 0 1\nInputVariable: b\n  range: 0 1\n"
                                     "OutputVariable: y\n  range: 0 1\n";
  EXPECT_EQ(sgfpt("fuzzy eval '" + (dir_ / "two.fll").string() + "' --at 0"), 2);
  EXPECT_NE(err().find("exactly one input and one output"), std::string::npos) << err();
  EXPECT_EQ(out(), "");
  EXPECT_EQ(sgfpt("fuzzy eval '" + good.string() + "'"), 2);
  EXPECT_NE(err().find("--at"), std::string::npos) << err();
  EXPECT_EQ(sgfpt("fuzzy eval '" + good.string() + "' --grid 1 0 5"), 2);
  EXPECT_NE(err().find("--grid"), std::string::npos) << err();
  std::ofstream(dir_ / "bad.fld") << "x y\n0.5 oops\n";
  EXPECT_EQ(sgfpt("fuzzy eval '" + good.string() + "' --fld '" + (dir_ / "bad.fld").string() + "'"), 2);
  EXPECT_NE(err().find("bad.fld:2"), std::string::npos) << err();
  EXPECT_EQ(out(), "");
  EXPECT_EQ(sgfpt("fuzzy eval '" + good.string() + "' --fld '" + (dir_ / "missing.fld").string() + "'"), 2);
  EXPECT_NE(err().find("missing.fld"), std::string::npos) << err();
  // A Mamdani system has no compiled evaluator: forcing one says why.
  std::ofstream(dir_ / "m.fll") << "Engine: m\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\n"
                                   "OutputVariable: y\n  range: 0 1\n  defuzzifier: Centroid 100\n"
                                   "  default: nan\n  aggregation: Maximum\n  term: b Triangle 0 0.5 1\n"
                                   "RuleBlock: r\n  implication: Minimum\n  activation: General\n"
                                   "  rule: if x is a then y is b\n";
  EXPECT_EQ(sgfpt("fuzzy eval '" + (dir_ / "m.fll").string() + "' --at 0.5"), 0) << err();
  EXPECT_EQ(sgfpt("fuzzy eval '" + (dir_ / "m.fll").string() + "' --at 0.5 --engine compiled"), 2);
  EXPECT_NE(err().find("does not compile"), std::string::npos) << err();
}

// `sgfpt plot --fuzzy FILE.fll`: a data column per input set (its membership in [0, 1]) and the
// curve y(x) as the descriptor's evaluator computes it, drawn in two panels; a bad file exits 2
// and creates nothing.
TEST_F(FuzzyEvalCli, PlotDrawsTheSetsAndTheCurve) {
  const fs::path file = kSource / "experiments/fuzzy/mu_c.fis";
  const auto system = io::load_fuzzy_system(file);
  const fs::path out = dir_ / "plot";
  ASSERT_EQ(sgfpt("plot --fuzzy '" + file.string() + "' --out '" + out.string() + "'"), 0) << err();
  EXPECT_TRUE(fs::exists(out / "fuzzy.png"));
  const std::string gp = slurp(out / "fuzzy.gp");
  EXPECT_NE(gp.find("set multiplot layout 2,1"), std::string::npos);
  EXPECT_NE(gp.find("unset multiplot"), std::string::npos);
  const std::string data = slurp(out / "fuzzy.dat");
  const auto rows = csv_rows(data);
  ASSERT_GT(rows.size(), 100u);
  ASSERT_GE(rows[0].size(), 4u) << "x, y and the sets";
  EXPECT_EQ(rows[0][0], "# x");
  const std::string fis = slurp(file);  // [Input1] comes first: its NumMFs is the first
  const std::size_t terms = std::stoul(fis.substr(fis.find("NumMFs=") + 7));
  EXPECT_EQ(rows[0].size(), 2 + terms) << "one column per input set of " << file;
  double lo = 1, hi = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << "row " << i;
    const double x = std::stod(rows[i][0]);
    EXPECT_EQ(std::stod(rows[i][1]), (*system->compiled)(x)) << "x = " << x;
    for (std::size_t c = 2; c < rows[i].size(); ++c) {
      lo = std::min(lo, std::stod(rows[i][c]));
      hi = std::max(hi, std::stod(rows[i][c]));
    }
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_GT(hi, 0.99) << "a set reaches its peak on the grid";
  std::ofstream(dir_ / "bad.fll") << "Engine: e\nInputVariable: x\n  range: 1 0\nOutputVariable: y\n  range: 0 1\n";
  EXPECT_EQ(sgfpt("plot --fuzzy '" + (dir_ / "bad.fll").string() + "' --out '" + (dir_ / "bad").string() + "'"), 2);
  EXPECT_NE(err().find("bad.fll"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// Issue 33: values that start with '-' (negative numbers, -inf, -nan) are values wherever they
// stand in --at's list; a number too large for a double is refused, not read as inf; a grid
// whose width overflows (HI - LO > 1.8e308) still has finite, evenly spaced points.
TEST_F(FuzzyEvalCli, NegativeInfiniteAndHugeValues) {
  const std::string file = cli_test::quoted(kSource / "experiments/fuzzy/mu_s.fll");
  ASSERT_EQ(sgfpt("fuzzy eval " + file + " --at 1 -inf 2 -1 -nan -Infinity inf"), 0) << err();
  std::vector<std::string> xs;
  for (const auto& row : csv_rows(out())) xs.push_back(row.at(0));
  EXPECT_EQ(xs, (std::vector<std::string>{"x", "1", "-inf", "2", "-1", "nan", "-inf", "inf"}));
  ASSERT_EQ(sgfpt("fuzzy eval --at -inf -2 " + file), 0) << err();  // before the file too
  EXPECT_EQ(csv_rows(out()).size(), 3u);
  for (const std::string huge : {"1e999", "-1e999", "1e309"}) {
    EXPECT_EQ(sgfpt("fuzzy eval " + file + " --at 0 " + huge), 2) << huge;
    EXPECT_EQ(err(), "error: --at " + huge + ": out of the range of a double (magnitude above "
                     "1.7976931348623157e308)\n");
    EXPECT_EQ(out(), "");
  }
  EXPECT_EQ(sgfpt("fuzzy eval " + file + " --grid 0 1e999 3"), 2);
  EXPECT_NE(err().find("--grid 1e999: out of the range of a double"), std::string::npos) << err();
  EXPECT_EQ(sgfpt("fuzzy eval " + file + " --at 0 abc"), 2);
  EXPECT_EQ(err(), "error: --at abc: expected a number\n");
  EXPECT_EQ(sgfpt("fuzzy eval " + file + " -inf"), 2);  // a value with no --at before it
  EXPECT_NE(err().find("-inf is not an option"), std::string::npos) << err();
  EXPECT_EQ(sgfpt("fuzzy eval " + file + " --at 1e-400"), 0) << err();  // underflow rounds to 0
  EXPECT_EQ(csv_rows(out()).at(1).at(0), "0");

  ASSERT_EQ(sgfpt("fuzzy eval " + file + " --grid -1e308 1e308 5"), 0) << err();
  xs.clear();
  for (const auto& row : csv_rows(out())) xs.push_back(row.at(0));
  EXPECT_EQ(xs, (std::vector<std::string>{"x", "-1e+308", "-5e+307", "0", "5e+307", "1e+308"}));
  ASSERT_EQ(sgfpt("fuzzy eval " + file + " --grid -1.7976931348623157e308 1.7976931348623157e308 3"), 0) << err();
  for (const auto& row : csv_rows(out()))
    for (const std::string& cell : row) EXPECT_TRUE(cell.find("nan") == std::string::npos &&
                                                    cell.find("inf") == std::string::npos) << out();
}

}  // namespace
