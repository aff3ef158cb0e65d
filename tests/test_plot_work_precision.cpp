// work_precision.gp of a real (short) accuracy study: the reference's accuracy per mode drawn at
// reference.json's self-convergence value, order-1 and order-4 guides whose slopes, measured
// from work_precision.dat, are -1 and -4 in log-log, a legend in a strip of at most 15 % of the
// height, only Okabe–Ito colours; drawn by gnuplot when installed.
#include <gtest/gtest.h>

#include <sgfpt/plot/plot_gnuplot.hpp>

#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "suite_test_util.hpp"

using suite_test::read_text;
using suite_test::TempDir;
namespace fs = std::filesystem;

namespace {

// A 1 s run at a 0.02 s period (test_accuracy_cli.cpp's): euler and rk4 ladders, both modes.
std::string study() {
  return R"({"name": "wp", "experiment": {
    "name": "short", "duration": 1.0,
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "controller": {"period": 0.02, "model": {"kind": "affine"}},
    "integrator": {"kind": "euler", "step": 1e-3}},
  "candidates": [{"kind": "euler", "steps": [2e-3, 1e-3, 5e-4, 2.5e-4]},
                 {"kind": "rk4", "steps": [2e-2, 1e-2, 5e-3, 2.5e-3]}],
  "modes": ["closed_loop", "open_loop"]})";
}

// The data block after the comment line starting with `comment` in a .dat file.
std::vector<std::pair<double, double>> guide(const std::string& dat, const std::string& comment) {
  std::vector<std::pair<double, double>> points;
  const size_t at = dat.find(comment);
  if (at == std::string::npos) return points;
  std::istringstream in(dat.substr(dat.find('\n', at) + 1));
  for (std::string line; std::getline(in, line) && !line.empty();) {
    const size_t a = line.find(','), b = line.find(',', a + 1);  // wall,rhs,error
    points.push_back({std::stod(line.substr(a + 1, b - a - 1)), std::stod(line.substr(b + 1))});
  }
  return points;
}

}  // namespace

TEST(WorkPrecision, FloorSlopeGuidesAndCompactLegend) {
  TempDir dir("plot_work_precision");
  suite_test::write_text(dir / "s.json", study());
  const fs::path out = dir / "o";
  const auto r = suite_test::sgfpt("accuracy " + (dir / "s.json").string() + " --out " + out.string() +
                                   " -q --gnuplot /no/such/gnuplot", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;  // the figure is not fatal: the script is written
  const std::string gp = read_text(out / "work_precision.gp"), dat = read_text(out / "work_precision.dat");

  // A floor per mode at reference.json's self-convergence max_difference, as a line and a label.
  const nlohmann::json ref = nlohmann::json::parse(read_text(out / "reference.json"));
  ASSERT_EQ(ref["self_convergence"].size(), 2u);
  for (const auto& s : ref["self_convergence"]) {
    const std::string mode = s["mode"], value = sgfpt::plot::number(s["max_difference"].get<double>());
    SCOPED_TRACE(mode);
    EXPECT_NE(gp.find("reference accuracy (" + mode + ")"), std::string::npos) << gp;
    EXPECT_NE(gp.find("first " + value + " "), std::string::npos) << value;
    EXPECT_NE(gp.find("  " + value + " with lines dt 3"), std::string::npos) << value;
  }
  // The guides: error ∝ N^-p between their two points, labelled.
  for (int order : {1, 4}) {
    SCOPED_TRACE(order);
    const auto g = guide(dat, "# guide: order " + std::to_string(order));
    ASSERT_EQ(g.size(), 2u);
    const double slope = std::log(g[1].second / g[0].second) / std::log(g[1].first / g[0].first);
    EXPECT_NEAR(slope, -order, 1e-9);
    EXPECT_GT(g[1].first, g[0].first);
    EXPECT_NE(gp.find("'order " + std::to_string(order) + "' at " + sgfpt::plot::number(g[1].first)),
              std::string::npos);
  }
  size_t dashed = 0;
  for (size_t at = gp.find("using 2:3 with lines dt 2"); at != std::string::npos;
       at = gp.find("using 2:3 with lines dt 2", at + 1))
    ++dashed;
  EXPECT_EQ(dashed, 2u);
  // The legend: integrators and modes once each (4 entries), in a strip of <= 15 % of the height.
  const size_t legend = gp.find("unset label\n");
  ASSERT_NE(legend, std::string::npos);
  const std::string tail = gp.substr(legend);  // outlives m: a smatch points into the string it searched
  std::smatch m;
  std::regex_search(tail, m, std::regex("set tmargin at screen ([0-9.]+)"));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_LE(std::stod(m[1]), 0.15);
  const std::string key = gp.substr(legend);
  for (const char* entry : {"'euler'", "'rk4'", "'closed_loop'", "'open_loop'"})
    EXPECT_NE(key.find("title " + std::string(entry)), std::string::npos) << entry;
  // Colours: Okabe–Ito only.
  const std::set<std::string> allowed(std::begin(sgfpt::plot::kColors), std::end(sgfpt::plot::kColors));
  const std::regex rgb("rgb '(#[0-9a-fA-F]{6})'");
  for (std::sregex_iterator it(gp.begin(), gp.end(), rgb), end; it != end; ++it)
    EXPECT_TRUE(allowed.count((*it)[1])) << (*it)[1];

  if (!suite_test::have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const auto p = suite_test::sgfpt("plot " + out.string(), dir.path);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_GT(fs::file_size(out / "work_precision.png"), 1000u);
}
