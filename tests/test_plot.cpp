// End-to-end tests of `sgfpt plot` (issue 5): every expected PNG of a run, a suite, an accuracy
// study, a sigmoid and a fuzzy model is a 1200x800 PNG with drawn (coloured) pixels in its plot
// area; a missing gnuplot gives the install hint and exit code 4, with the scripts written.
// PNGs are decoded for real (png_test_util.hpp).
#include <sys/wait.h>
#include <unistd.h>
#include <gtest/gtest.h>

#include <sgfpt/io/output_dir.hpp>

#include "png_test_util.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {
using png_test::coloured_pixels;
using png_test::decode_png;
using png_test::expect_figure;
using png_test::Image;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command line; returns the exit status (stderr to `err` when given).
int sh(const std::string& cmd, const fs::path& err = {}) {
  const std::string line = cmd + (err.empty() ? " >/dev/null 2>&1" : " >/dev/null 2>'" + err.string() + "'");
  const int rc = std::system(line.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string exe() { return std::string("'") + SGFPT_EXE + "'"; }

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sgfpt_test_plot_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }
  // A 0.5 s run of the paper's affine adaptive experiment.
  fs::path small_run() {
    nlohmann::json e = nlohmann::json::parse(
        slurp(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json"));
    e["duration"] = 0.5;
    e["metrics"]["from"] = 0.1;
    std::ofstream(dir_ / "small.json") << e.dump(2);
    EXPECT_EQ(sh(exe() + " run '" + (dir_ / "small.json").string() + "' --out '" +
                 (dir_ / "run").string() + "'"), 0);
    return dir_ / "run";
  }
  fs::path dir_;
};

// Tests that draw need gnuplot (Debian gnuplot-nox); the missing-gnuplot test does not.
#define REQUIRE_GNUPLOT() \
  if (sh("command -v gnuplot") != 0) GTEST_SKIP() << "gnuplot not installed"

TEST_F(PlotTest, BlankPlotHasNoColouredPixels) {  // the pixel count is a real check
  REQUIRE_GNUPLOT();
  std::ofstream(dir_ / "blank.gp")
      << "set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2\n"
         "set output 'blank.png'\nset grid\nset key box\nset xrange [0:10]\nset yrange [0:1]\n"
         "set title 'blank'\nset xlabel 't (s)'\nplot NaN title 'nothing'\n";
  ASSERT_EQ(sh("cd '" + dir_.string() + "' && gnuplot blank.gp"), 0);
  const Image img = decode_png(dir_ / "blank.png");
  EXPECT_EQ(img.width, 1200u);
  EXPECT_LT(coloured_pixels(img), 100u);
}

constexpr const char* kRunFigures[] = {"tracking", "tracking_error", "accelerations", "tuning"};

TEST_F(PlotTest, RunDirectoryGetsEveryFigure) {
  REQUIRE_GNUPLOT();
  const fs::path run = small_run();
  ASSERT_EQ(sh(exe() + " plot '" + run.string() + "'"), 0);
  for (const char* f : kRunFigures) expect_figure(run, f);
  // The scripts read the data in place, so they redraw from their directory.
  EXPECT_NE(slurp(run / "tracking.gp").find("'series.csv'"), std::string::npos);
  fs::remove(run / "tuning.png");
  EXPECT_EQ(sh("cd '" + run.string() + "' && gnuplot tuning.gp"), 0);
  expect_figure(run, "tuning");
}

TEST_F(PlotTest, MissingGnuplotExitsFourAndKeepsTheScripts) {
  const fs::path run = small_run();
  const fs::path err = dir_ / "err.txt";
  for (const std::string& how : {exe() + " plot '" + run.string() + "' --gnuplot /nonexistent/gnuplot",
                                 "env PATH=/nonexistent " + exe() + " plot '" + run.string() + "'"}) {
    SCOPED_TRACE(how);
    for (const char* f : kRunFigures) fs::remove(run / (std::string(f) + ".gp"));
    EXPECT_EQ(sh(how, err), 4);
    EXPECT_NE(slurp(err).find("apt-get install gnuplot-nox"), std::string::npos) << slurp(err);
    for (const char* f : kRunFigures) {
      EXPECT_TRUE(fs::exists(run / (std::string(f) + ".gp"))) << f;
      EXPECT_FALSE(fs::exists(run / (std::string(f) + ".png"))) << f;
    }
  }
}

TEST_F(PlotTest, FixedPointsAndFuzzyModel) {
  REQUIRE_GNUPLOT();
  std::ofstream(dir_ / "sigmoid.json") << R"({"kind": "tanh_generated", "K": 0.5, "D": 0.6})";
  ASSERT_EQ(sh(exe() + " plot --fixed-point '" + (dir_ / "sigmoid.json").string() + "' --out '" +
               (dir_ / "fp").string() + "'"), 0);
  expect_figure(dir_ / "fp", "fixed_point");
  // Paper Fig. 1: two fixed points, the contractive one at about 0.7.
  const std::string points = slurp(dir_ / "fp" / "fixed_point_points.dat");
  EXPECT_NE(points.find("0.71309"), std::string::npos) << points;
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'), 3) << points;

  const fs::path model = fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/fully_soft_adaptive.json";
  nlohmann::json m = nlohmann::json::parse(slurp(model))["controller"]["model"];
  std::ofstream(dir_ / "model.json") << m.dump();
  ASSERT_EQ(sh(exe() + " plot --fuzzy '" + (dir_ / "model.json").string() + "' --out '" +
               (dir_ / "fz").string() + "'"), 0);
  expect_figure(dir_ / "fz", "fuzzy");
}

TEST_F(PlotTest, BadSigmoidIsExitTwoWithItsPointer) {
  std::ofstream(dir_ / "bad.json") << R"({"kind": "tanh_generated", "K": "half"})";
  const fs::path err = dir_ / "err.txt";
  EXPECT_EQ(sh(exe() + " plot --fixed-point '" + (dir_ / "bad.json").string() + "' --out '" +
               (dir_ / "o").string() + "'", err), 2);
  EXPECT_NE(slurp(err).find("/K:"), std::string::npos) << slurp(err);
  EXPECT_EQ(sh(exe() + " plot '" + dir_.string() + "'", err), 2);  // nothing to draw
}

TEST_F(PlotTest, SuiteGridListMonteCarloAndAccuracy) {
  REQUIRE_GNUPLOT();
  const std::string head = "run,block,sample,status,/a,/b,max_abs_error_1,max_abs_error_2,rms_error_1,"
                           "rms_error_2,integrator_steps,rhs_evaluations,wall_time_s\n";
  std::string grid = head, mc = head;
  for (int i = 0; i < 12; ++i) {
    const double e = 1e-5 * (1 + i);
    grid += fmt::format("r{},g,{},ok,{},{},{},{},{},{},100,100,0.01\n", i, i, i / 3, i % 3, e, 2 * e, e / 2, e);
  }
  for (int i = 0; i < 60; ++i) {
    const double e = 1e-5 * (1 + (i * 7919 % 97) / 10.0);
    mc += fmt::format("m{},mc,{},ok,0.{},1.{},{},{},{},{},100,100,0.01\n", i, i, i, i, e, e, e, e);
  }
  const std::pair<std::string, std::string> cases[] = {{"grid", grid}, {"mc", mc}};
  for (const auto& [name, csv] : cases) {
    fs::create_directories(dir_ / name);
    std::ofstream(dir_ / name / "summary.csv") << csv;
    std::ofstream(dir_ / name / "suite.json")
        << (name == "mc" ? R"({"name": "mc", "monte_carlo": [{"name": "mc", "samples": 60, "parameters": {"/a": {}, "/b": {}}}]})"
                         : R"({"name": "g", "grid": [{"name": "g", "parameters": {"/a": [0, 1, 2, 3], "/b": [0, 1, 2]}}]})");
    sgfpt::io::write_marker(dir_ / name, sgfpt::io::OutputKind::suite);  // plot writes only into sgfpt's
    ASSERT_EQ(sh(exe() + " plot '" + (dir_ / name).string() + "'"), 0) << name;
  }
  // Figures are named by their block (tests/test_plot_suite_figures.cpp checks their scripts).
  expect_figure(dir_ / "grid", "g_heatmap");
  expect_figure(dir_ / "grid", "g_metrics");
  expect_figure(dir_ / "grid", "g_histograms");
  expect_figure(dir_ / "mc", "mc_histograms");
  EXPECT_GT(coloured_pixels(decode_png(dir_ / "mc" / "mc_boxplots.png")), 300u);  // compare's own size
  // The counts' axis starts at 0: gnuplot's autoscale would start it at the smallest count,
  // hiding every bar of that height.
  EXPECT_NE(slurp(dir_ / "mc" / "mc_histograms.gp").find("set yrange [0:*]"), std::string::npos);

  std::string acc = "integrator,setting,mode,error_max,error_rms,error_final,rhs_evaluations,steps,wall_time_s\n";
  for (const char* integ : {"euler", "rk4"})
    for (int k = 1; k <= 4; ++k)
      acc += fmt::format("{},step,closed_loop,{},1e-3,1e-3,{},{},{}\n", integ, 1e-2 / (k * k),
                         1000 * k, 1000 * k, 0.001 * k);
  fs::create_directories(dir_ / "acc");
  std::ofstream(dir_ / "acc" / "accuracy.csv") << acc;
  sgfpt::io::write_marker(dir_ / "acc", sgfpt::io::OutputKind::accuracy);
  ASSERT_EQ(sh(exe() + " plot '" + (dir_ / "acc").string() + "'"), 0);
  expect_figure(dir_ / "acc", "work_precision", 400);  // 2 short lines of 4 points
}

// Plots of nothing (issue: data safety, item 10): exit 3 with our message, no gnuplot error.
// A run that fails in its first control cycle: the plant starts at q1 = 0, where the observed
// response start_of_cycle is singular.
nlohmann::json failing_run(const std::string& name) {
  nlohmann::json e = nlohmann::json::parse(
      slurp(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json"));
  e["name"] = name;
  e["duration"] = 0.2;
  e["initial_state"] = {{"q", {0.0, 0.0}}, {"qdot", {0.0, 0.0}}};
  e["controller"]["response"] = "start_of_cycle";
  return e;
}

void expect_nothing_drawn(const fs::path& dir, const fs::path& err, const std::string& says) {
  const std::string text = slurp(err);
  EXPECT_NE(text.find(says), std::string::npos) << text;
  EXPECT_NE(text.find("nothing to draw"), std::string::npos) << text;
  EXPECT_EQ(text.find("gnuplot"), std::string::npos) << text;
  for (const auto& f : fs::directory_iterator(dir))
    EXPECT_NE(f.path().extension(), ".png") << f.path();
}

TEST_F(PlotTest, RunWithoutDataRowsExitsThree) {
  REQUIRE_GNUPLOT();
  std::ofstream(dir_ / "fail.json") << failing_run("fail").dump();
  ASSERT_EQ(sh(exe() + " run '" + (dir_ / "fail.json").string() + "' --out '" +
               (dir_ / "fail").string() + "'"), 3);
  ASSERT_EQ(sh(exe() + " plot '" + (dir_ / "fail").string() + "'", dir_ / "err.txt"), 3)
      << slurp(dir_ / "err.txt");
  expect_nothing_drawn(dir_ / "fail", dir_ / "err.txt",
                       (dir_ / "fail" / "series.csv").string() +
                           ": no data rows (the run ended 'singular' before its first row: ");
  const fs::path run = small_run();  // hand-made: a complete run with its rows removed
  const std::string series = slurp(run / "series.csv");
  std::ofstream(run / "series.csv") << series.substr(0, series.find('\n') + 1);
  ASSERT_EQ(sh(exe() + " plot '" + run.string() + "'", dir_ / "err.txt"), 3);
  expect_nothing_drawn(run, dir_ / "err.txt", "series.csv: no data rows; nothing to draw");
}

TEST_F(PlotTest, SuiteWithoutMetricsExitsThreeAndAPartialOneIsDrawn) {
  REQUIRE_GNUPLOT();
  nlohmann::json ok = nlohmann::json::parse(
      slurp(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json"));
  ok["duration"] = 0.2;
  ok["metrics"]["from"] = 0.0;
  const nlohmann::json none = {{"name", "none"}, {"experiments", {failing_run("a"), failing_run("b")}}};
  const nlohmann::json some = {{"name", "some"}, {"experiments", {failing_run("a"), ok}}};
  std::ofstream(dir_ / "none.suite.json") << none.dump();
  std::ofstream(dir_ / "some.suite.json") << some.dump();
  for (const char* name : {"none", "some"})
    ASSERT_EQ(sh(exe() + " suite '" + (dir_ / (std::string(name) + ".suite.json")).string() +
                 "' --out '" + (dir_ / name).string() + "' -j 1 --quiet"), 3) << name;
  ASSERT_EQ(sh(exe() + " plot '" + (dir_ / "none").string() + "'", dir_ / "err.txt"), 3)
      << slurp(dir_ / "err.txt");
  expect_nothing_drawn(dir_ / "none", dir_ / "err.txt",
                       (dir_ / "none" / "summary.csv").string() +
                           ": none of its 2 runs has metrics (2 singular)");
  // Some runs with metrics: those are drawn, the failed one is a labelled gap.
  ASSERT_EQ(sh(exe() + " plot '" + (dir_ / "some").string() + "'", dir_ / "err.txt"), 0)
      << slurp(dir_ / "err.txt");
  expect_figure(dir_ / "some", "experiments_metrics", 300);
  EXPECT_NE(slurp(dir_ / "some" / "experiments_metrics.dat").find("a (singular),NaN"), std::string::npos);
}

}  // namespace
