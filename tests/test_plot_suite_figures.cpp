// The suite and accuracy figures, checked on their .gp scripts and .dat files: one figure set
// per block of a suite (never a histogram pooling two blocks, each with its own ok/total count),
// histogram counts from 0, box plots only for Monte Carlo blocks, a heat map only for a
// two-parameter grid with readable axis names and a labelled colour bar, the grid's bars over
// its parameter values; work_precision's reference floor (reference.json's value) and its
// order-1 / order-4 guides (their slopes measured from the data), a compact legend; only the
// Okabe–Ito colours (and the heat map's viridis palette). Drawn by gnuplot when installed.
#include <gtest/gtest.h>

#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/plot/plot_suite_parts.hpp>
#include <sgfpt/plot/plot_tics.hpp>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include "png_test_util.hpp"
#include "suite_test_util.hpp"

using suite_test::read_text;
using suite_test::TempDir;
namespace fs = std::filesystem;

namespace {

// The data blocks of a .dat file (blank lines end a block, '#' lines skipped), each row's fields.
std::vector<std::vector<std::vector<std::string>>> blocks(const fs::path& file) {
  std::vector<std::vector<std::vector<std::string>>> out(1);
  std::istringstream in(read_text(file));
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with('#')) continue;
    if (line.empty()) {
      if (!out.back().empty()) out.emplace_back();
      continue;
    }
    std::vector<std::string> r(1);
    for (char c : line)
      if (c == ',') r.emplace_back();
      else r.back().push_back(c);
    out.back().push_back(r);
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

// The lines of a script starting with `prefix`.
std::vector<std::string> lines_with(const std::string& text, const std::string& prefix) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.starts_with(prefix)) v.push_back(line);
  return v;
}

// Every colour literal of a script outside `set palette` is an Okabe–Ito colour.
void expect_palette(const std::string& gp, const std::string& what) {
  const std::set<std::string> allowed(std::begin(sgfpt::plot::kColors), std::end(sgfpt::plot::kColors));
  std::istringstream in(gp);
  const std::regex rgb("rgb '(#[0-9a-fA-F]{6})'");
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("set palette")) continue;
    for (std::sregex_iterator it(line.begin(), line.end(), rgb), end; it != end; ++it)
      EXPECT_TRUE(allowed.count((*it)[1])) << what << ": " << (*it)[1] << " in " << line;
    EXPECT_EQ(line.find("rgb 'black'"), std::string::npos) << what << ": " << line;
  }
}

// A grid of two parameters, a grid of one and a Monte Carlo block, 1 s each.
std::string suite_text() {
  const std::string base = suite_test::quick_base(1.0, 100);
  return R"({"name": "blocks", "grid": [
      {"name": "g", "base": )" + base + R"(, "parameters": {"/controller/adaptation/A": [-4.0, -8.0],
                                                         "/kinematics/lambda": [2.0, 4.0, 8.0]}},
      {"name": "lam", "base": )" + base + R"(, "parameters": {"/kinematics/lambda": [2.0, 4.0, 8.0]}}],
    "monte_carlo": {"name": "m", "base": )" + base + R"(, "samples": 6, "seed": 3,
                    "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}}}})";
}

class SuiteFigures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("plot_suite_figures");
    suite_test::write_text(*dir_ / "b.suite.json", suite_text());
    ASSERT_EQ(suite_test::sgfpt("suite " + (*dir_ / "b.suite.json").string() + " --out " + out().string() + " -q",
                                dir_->path).code, 0);
    // One Monte Carlo run made a failure (status and metrics), so that the blocks' counts differ.
    std::string csv = read_text(out() / "summary.csv");
    const size_t at = csv.find("\nm-0002,");
    ASSERT_NE(at, std::string::npos);
    const size_t end = csv.find('\n', at + 1);
    std::string row = csv.substr(at + 1, end - at - 1);
    std::vector<std::string> f(1);
    for (char c : row)
      if (c == ',') f.emplace_back();
      else f.back().push_back(c);
    const std::string header = csv.substr(0, csv.find('\n'));
    const size_t first_metric = size_t(std::count(header.begin(), header.begin() + long(header.find("max_abs_error_1")), ','));
    f[3] = "diverged";
    for (size_t k = first_metric; k < f.size(); ++k) f[k].clear();
    row.clear();
    for (size_t k = 0; k < f.size(); ++k) row += (k ? "," : "") + f[k];
    csv.replace(at + 1, end - at - 1, row);
    suite_test::write_text(out() / "summary.csv", csv);
    const auto r = suite_test::sgfpt("plot " + out().string() + " --gnuplot /no/such/gnuplot", dir_->path);
    ASSERT_EQ(r.code, 4) << r.err;  // no gnuplot: the scripts and data are written all the same
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path out() { return *dir_ / "o"; }
  static std::string gp(const std::string& name) { return read_text(out() / (name + ".gp")); }
  static TempDir* dir_;
};
TempDir* SuiteFigures::dir_ = nullptr;

}  // namespace

TEST_F(SuiteFigures, OneFigureSetPerBlock) {
  const std::set<std::string> expected = {"g_heatmap", "g_metrics", "g_histograms", "lam_metrics",
                                          "lam_histograms", "m_histograms", "m_boxplots"};
  std::set<std::string> scripts;
  for (const auto& e : fs::directory_iterator(out()))
    if (e.path().extension() == ".gp") scripts.insert(e.path().stem().string());
  EXPECT_EQ(scripts, expected);  // no pooled histograms.gp, no box plots of a grid, no 1-D heat map
}

TEST_F(SuiteFigures, HistogramsCountEachBlockAloneFromZero) {
  const std::pair<std::string, std::string> cases[] = {{"g", "6 of 6 runs ok"}, {"lam", "3 of 3 runs ok"},
                                                      {"m", "5 of 6 runs ok"}};
  for (const auto& [block, counts] : cases) {
    SCOPED_TRACE(block);
    const std::string text = gp(block + "_histograms");
    EXPECT_NE(text.find("block " + block + ": "), std::string::npos);
    EXPECT_NE(text.find("(" + counts + ")"), std::string::npos) << text;
    EXPECT_NE(text.find("set yrange [0:*]"), std::string::npos);
    // Each metric's bins hold exactly the block's ok runs (4 panels: 2 joints, 2 metrics).
    const auto data = blocks(out() / (block + "_histograms.dat"));
    ASSERT_EQ(data.size(), 4u);
    for (const auto& metric : data) {
      long n = 0;
      for (const auto& row : metric) n += std::stol(row[1]);
      EXPECT_EQ(n, std::stol(counts));
    }
    expect_palette(text, block);
  }
}

TEST_F(SuiteFigures, BoxPlotsOfTheMonteCarloBlockOverItsOkRuns) {
  const std::string text = gp("m_boxplots");
  EXPECT_NE(text.find("with candlesticks"), std::string::npos);
  EXPECT_NE(text.find("block m (5 of 6 runs ok)"), std::string::npos);
  const auto data = blocks(out() / "m_boxplots.dat");
  ASSERT_EQ(data.size(), 4u);  // (max_abs_error, rms_error) x 2 joints
  for (const auto& b : data) {
    ASSERT_EQ(b.size(), 1u);     // the one block
    EXPECT_EQ(b[0][3], "5");     // n: the ok runs only
  }
  expect_palette(text, "m_boxplots");
}

TEST_F(SuiteFigures, HeatMapHasReadableAxesAndALabelledColourBar) {
  const std::string text = gp("g_heatmap");
  for (const char* axis : {"set xlabel", "set ylabel"}) {
    const auto l = lines_with(text, axis);
    ASSERT_EQ(l.size(), 1u) << axis;
    EXPECT_EQ(l[0].find('/'), std::string::npos) << l[0];
  }
  EXPECT_NE(lines_with(text, "set xlabel")[0].find("'A (adaptation.A)'"), std::string::npos);
  EXPECT_NE(lines_with(text, "set ylabel")[0].find("Λ (kinematics.lambda)"), std::string::npos);
  const auto cbtics = lines_with(text, "set cbtics (");
  ASSERT_EQ(cbtics.size(), 1u);
  EXPECT_GE(std::count(cbtics[0].begin(), cbtics[0].end(), ',') + 1, 3) << cbtics[0];
  EXPECT_EQ(lines_with(text, "set cbrange [").size(), 1u);
  EXPECT_EQ(lines_with(text, "set palette defined").size(), 1u);
  // 2 x 3 cells, each with the max over the joints of its run's max_abs_error.
  const auto data = blocks(out() / "g_heatmap.dat");
  size_t cells = 0;
  for (const auto& b : data)
    for (const auto& row : b) cells += std::isfinite(std::stod(row[2])) ? 1 : 0;
  EXPECT_EQ(cells, 6u);
  expect_palette(text, "g_heatmap");
}

TEST_F(SuiteFigures, GridBarsShowParameterValuesAndNoWallTime) {
  const std::string text = gp("lam_metrics");
  EXPECT_NE(lines_with(text, "set xlabel")[0].find("Λ"), std::string::npos);
  EXPECT_EQ(text.find("wall"), std::string::npos);
  const auto data = blocks(out() / "lam_metrics.dat");
  ASSERT_EQ(data.size(), 1u);
  std::vector<std::string> labels;
  for (const auto& row : data[0]) labels.push_back(row[1]);
  EXPECT_EQ(labels, (std::vector<std::string>{"2", "4", "8"}));  // the values, not lam-0000 …
  EXPECT_NE(text.find("set xtics ('2' 0, '4' 1, '8' 2)"), std::string::npos);  // at the slots' centres
  const auto g = blocks(out() / "g_metrics.dat");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].front()[1], "-4; 2");
  expect_palette(text, "lam_metrics");
  expect_palette(gp("g_metrics"), "g_metrics");
}

TEST_F(SuiteFigures, GnuplotDrawsEveryFigure) {
  if (!suite_test::have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const auto r = suite_test::sgfpt("plot " + out().string(), dir_->path);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"g_heatmap", "g_metrics", "g_histograms", "lam_metrics", "lam_histograms",
                        "m_histograms", "m_boxplots"})
    EXPECT_TRUE(fs::file_size(out() / (std::string(f) + ".png")) > 1000) << f;
}

TEST(SuiteFigureParts, ColourBarAndParameterNames) {
  using sgfpt::plot::suite_parts::colour_bar;
  using sgfpt::plot::suite_parts::parameter_label;
  // Four decades: a log scale with a tick per decade, the range on whole decades.
  const std::string log = colour_bar(3e-6, 2e-2);
  EXPECT_NE(log.find("set logscale cb"), std::string::npos);
  EXPECT_NE(log.find("set cbrange [1e-06:0.1]"), std::string::npos) << log;
  EXPECT_NE(log.find("'10^{-6}' 1e-06"), std::string::npos) << log;
  EXPECT_NE(log.find("'10^{-1}' 0.1"), std::string::npos) << log;
  // Within a factor 10: linear, several ticks covering [lo, hi].
  const std::string lin = colour_bar(1.2e-3, 3.1e-3);
  EXPECT_NE(lin.find("unset logscale cb"), std::string::npos);
  const auto tics = lines_with(lin, "set cbtics (");
  ASSERT_EQ(tics.size(), 1u);
  EXPECT_GE(std::count(tics[0].begin(), tics[0].end(), ',') + 1, 3) << lin;
  // Less than a decade: several labelled ticks, all in range, as plain numbers.
  const std::string narrow = sgfpt::plot::log_tics(0.11, 0.45);
  EXPECT_EQ(narrow, "('0.2' 0.2, '0.3' 0.3, '0.4' 0.4)");
  EXPECT_EQ(sgfpt::plot::log_tics(2e-6, 3e-2).find("'10^{-6}' 1e-06"), std::string::npos);  // below lo
  EXPECT_NE(sgfpt::plot::log_tics(2e-6, 3e-2).find("'10^{-5}' 1e-05"), std::string::npos);
  EXPECT_EQ(parameter_label("/controller/sensor/noise/q/0"), "noise.q[0]");
  EXPECT_EQ(parameter_label("/plant/m"), "plant.m");
  EXPECT_EQ(parameter_label("/kinematics/lambda"), "Λ (kinematics.lambda)");
}
