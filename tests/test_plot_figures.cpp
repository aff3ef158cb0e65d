// Properties of the figures `sgfpt plot` writes, read from the generated .gp scripts (issue 17):
// time axes of exactly the data's [t0, t_end], the log-scale |e| panel under every tracking
// figure, readable error ticks, the tuning figure only where it shows something (and its buffer
// axis labelled with a unit), only Okabe–Ito colours, the --format option (SVG and PDF files
// checked by their signatures and aspect), a bad --format list refused with nothing written,
// and --fixed-point / --fuzzy given as inline JSON.
#include <sys/wait.h>
#include <unistd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int sh(const std::string& cmd, const fs::path& err = {}) {
  const std::string line = cmd + (err.empty() ? " >/dev/null 2>&1" : " >/dev/null 2>'" + err.string() + "'");
  const int rc = std::system(line.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string exe() { return std::string("'") + SGFPT_EXE + "'"; }
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

#define REQUIRE_GNUPLOT() \
  if (sh("command -v gnuplot") != 0) GTEST_SKIP() << "gnuplot not installed"

// The Okabe–Ito palette (kColors of plot_gnuplot.hpp, written out again here on purpose).
const std::set<std::string> kOkabeIto = {"#000000", "#e69f00", "#56b4e9", "#009e73",
                                         "#f0e442", "#0072b2", "#d55e00", "#cc79a7"};

// Every colour a script names: rgb literals, and colour names after lc/tc/fc.
std::vector<std::string> colours_of(const std::string& script) {
  std::vector<std::string> c;
  const std::regex rgb(R"(rgb(?:color)?\s+['"]([^'"]+)['"])");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), rgb); it != std::sregex_iterator(); ++it)
    c.push_back((*it)[1]);
  const std::regex named(R"(\b(?:lc|tc|fc|linecolor|textcolor|fillcolor)\s+['"]([^'"]+)['"])");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), named); it != std::sregex_iterator(); ++it)
    c.push_back((*it)[1]);
  return c;
}

void expect_okabe_ito(const fs::path& dir) {
  int scripts = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".gp") continue;
    ++scripts;
    const std::string s = slurp(e.path());
    EXPECT_EQ(s.find("palette"), std::string::npos) << e.path();
    for (const std::string& c : colours_of(s)) {
      std::string lower = c;
      std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
      EXPECT_TRUE(kOkabeIto.count(lower)) << e.path() << ": colour " << c;
    }
  }
  EXPECT_GT(scripts, 0) << dir;
}

// The first and last t of a CSV's data rows.
std::pair<double, double> span_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, first, last;
  std::getline(in, line);
  while (std::getline(in, line))
    if (!line.empty()) (first.empty() ? first : last) = line, last = line;
  return {std::stod(first.substr(0, first.find(','))), std::stod(last.substr(0, last.find(',')))};
}

// Every "set xrange [a:b]" of a script.
std::vector<std::pair<double, double>> xranges(const std::string& script) {
  std::vector<std::pair<double, double>> r;
  const std::regex re(R"(set xrange \[([^:\]]+):([^\]]+)\])");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), re); it != std::sregex_iterator(); ++it)
    r.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return r;
}

// The script's text between its k-th "plot " command (0-based) and the one before it.
std::vector<std::string> plot_sections(const std::string& script) {
  std::vector<std::string> parts(1);
  std::istringstream in(script);
  std::string line;
  while (std::getline(in, line)) {
    parts.back() += line + "\n";
    if (line.rfind("plot ", 0) == 0) parts.emplace_back();
  }
  return parts;  // parts[k] ends with plot k; the last holds what follows the last plot
}

class PlotFigures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sgfpt_test_plot_figures_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }
  // A short run of a paper experiment, changed by `edit`; returns its directory.
  template <class Edit>
  fs::path run(const std::string& paper, const std::string& name, double duration, Edit edit) {
    nlohmann::json e = nlohmann::json::parse(slurp(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper" / (paper + ".json")));
    e["duration"] = duration;
    e["metrics"]["from"] = duration / 5;
    edit(e);
    std::ofstream(dir_ / (name + ".json")) << e.dump(2);
    EXPECT_EQ(sh(exe() + " run " + q(dir_ / (name + ".json")) + " --out " + q(dir_ / name)), 0);
    return dir_ / name;
  }
  fs::path run(const std::string& paper, const std::string& name, double duration = 0.5) {
    return run(paper, name, duration, [](nlohmann::json&) {});
  }
  fs::path dir_;
};

TEST_F(PlotFigures, TimeAxesAreTheDataSpan) {
  REQUIRE_GNUPLOT();
  const fs::path r = run("affine_adaptive", "run", 0.6);
  ASSERT_EQ(sh(exe() + " plot " + q(r)), 0);
  const auto [t0, t1] = span_of(r / "series.csv");
  EXPECT_GT(t1, t0);
  for (const char* f : {"tracking", "tracking_error", "accelerations", "tuning"}) {
    const auto ranges = xranges(slurp(r / (std::string(f) + ".gp")));
    ASSERT_FALSE(ranges.empty()) << f;
    for (const auto& [a, b] : ranges) {
      EXPECT_DOUBLE_EQ(a, t0) << f;
      EXPECT_DOUBLE_EQ(b, t1) << f;
    }
  }
  // Overlaid runs of different lengths: from the earliest start to the latest end.
  const fs::path s = run("affine_nonadaptive", "short", 0.3);
  ASSERT_EQ(sh(exe() + " plot " + q(r) + " " + q(s) + " --overlay --out " + q(dir_ / "overlay")), 0);
  for (const char* f : {"overlay_error", "overlay_torque"}) {
    const auto ranges = xranges(slurp(dir_ / "overlay" / (std::string(f) + ".gp")));
    ASSERT_EQ(ranges.size(), 1u) << f;
    EXPECT_DOUBLE_EQ(ranges[0].first, t0);
    EXPECT_DOUBLE_EQ(ranges[0].second, t1);
  }
  // Its linear error panels in a unit scaled to the errors, as the tracking figure's.
  const std::string err = slurp(dir_ / "overlay" / "overlay_error.gp");
  EXPECT_NE(err.find("'t':(escale*column('e1'))"), std::string::npos);
  EXPECT_NE(err.find("set ylabel sprintf('e_1 (%s)', eunit)"), std::string::npos);
  expect_okabe_ito(r);
  expect_okabe_ito(dir_ / "overlay");
}

// The tracking figure of a script: three panels, the last |e| on a log scale with a positive
// lower bound, the middle one in a unit chosen for the data with plain tick labels.
void expect_tracking_panels(const fs::path& gp) {
  const std::string s = slurp(gp);
  EXPECT_NE(s.find("set multiplot layout 3,1"), std::string::npos) << gp;
  const std::vector<std::string> p = plot_sections(s);
  ASSERT_EQ(p.size(), 4u) << gp;  // three plots and what follows
  EXPECT_EQ(p[0].find("set logscale y"), std::string::npos) << gp;
  EXPECT_EQ(p[1].find("set logscale y"), std::string::npos) << gp;
  EXPECT_NE(p[2].find("set logscale y"), std::string::npos) << gp;
  EXPECT_NE(p[2].find("set yrange [elo:ehi]"), std::string::npos) << gp;
  EXPECT_NE(p[2].find("(abs("), std::string::npos) << gp;  // |e| plotted, not e
  EXPECT_NE(s.find("1e-12"), std::string::npos) << gp;      // the floor: no log of zero
  // The linear errors: scaled to their unit, tick labels without padding zeros.
  EXPECT_NE(p[1].find("set format y '% g'"), std::string::npos) << gp;
  EXPECT_NE(p[1].find("set ylabel sprintf('e_j = q_j^N - q_j (%s)', eunit)"), std::string::npos) << gp;
  EXPECT_NE(p[1].find("escale*"), std::string::npos) << gp;
  EXPECT_NE(s.find("word('prad nrad µrad mrad rad'"), std::string::npos) << gp;
  // One left edge for the legends of all panels.
  EXPECT_NE(s.find("set key at screen 0.78, graph 1 left top"), std::string::npos) << gp;
}

TEST_F(PlotFigures, TrackingHasLogErrorPanelAndScaledUnit) {
  REQUIRE_GNUPLOT();
  const fs::path r = run("affine_adaptive", "run");
  ASSERT_EQ(sh(exe() + " plot " + q(r)), 0);
  expect_tracking_panels(r / "tracking.gp");
  // gnuplot's own view of the unit: a run of a few 0.01 rad errors is drawn in mrad.
  const std::string s = slurp(r / "tracking.gp");
  const size_t end = s.find("set ylabel 'q_j (rad)'");
  ASSERT_NE(end, std::string::npos);
  std::ofstream(r / "unit.gp") << "set datafile separator ','\nset print 'unit.txt'\n"
                               << s.substr(s.find("emax = 0"), end - s.find("emax = 0"))
                               << "print eunit, ' ', elo, ' ', ehi\n";
  ASSERT_EQ(sh("cd " + q(r) + " && gnuplot unit.gp"), 0);
  std::istringstream out(slurp(r / "unit.txt"));
  std::string unit;
  double lo = 0, hi = 0;
  out >> unit >> lo >> hi;
  EXPECT_EQ(unit, "mrad");
  EXPECT_GE(lo, 1e-12);
  EXPECT_GT(hi, lo);
}

TEST_F(PlotFigures, TuningOnlyForSgfptWithTunerAndBufferLabelled) {
  REQUIRE_GNUPLOT();
  const fs::path on = run("affine_adaptive", "on");
  ASSERT_EQ(sh(exe() + " plot " + q(on)), 0);
  ASSERT_TRUE(fs::exists(on / "tuning.png"));
  const std::string t = slurp(on / "tuning.gp");
  const std::vector<std::string> p = plot_sections(t);
  ASSERT_EQ(p.size(), 3u);
  // The buffer panel: what it holds (docs/model.md §4.4) and its unit, (rad/s²)².
  EXPECT_NE(p[1].find("forgetting buffer b_j"), std::string::npos);
  EXPECT_NE(p[1].find("set ylabel (bk == 0 ? 'b_j ((rad/s^2)^2)' : sprintf('b_j (10^{%d} (rad/s^2)^2)', bk))"),
            std::string::npos);
  EXPECT_NE(p[1].find("bscale*column('buffer1')"), std::string::npos);
  // α: a margin above its largest value (not hidden on the border).
  EXPECT_NE(p[0].find("1.08*amax"), std::string::npos);
  EXPECT_NE(p[0].find("set ylabel 'α_j"), std::string::npos);

  using nlohmann::json;
  const fs::path rfpt = run("affine_adaptive", "rfpt", 0.3, [](json& e) {
    e["controller"]["adaptation"] = {{"kind", "rfpt"}, {"tuner", {{"kind", "forgetting_buffer"}}}};
  });
  const fs::path none = run("affine_nonadaptive", "none", 0.3);
  const fs::path off = run("affine_adaptive", "off", 0.3, [](json& e) {
    e["controller"]["adaptation"]["tuner"] = {{"kind", "none"}};
  });
  for (const fs::path& d : {rfpt, none, off}) {
    ASSERT_EQ(nlohmann::json::parse(slurp(d / "experiment.json"))["controller"]["law"], "fpt") << d;
    ASSERT_EQ(sh(exe() + " plot " + q(d)), 0) << d;
    EXPECT_TRUE(fs::exists(d / "tracking.png")) << d;
    EXPECT_FALSE(fs::exists(d / "tuning.gp")) << d;
    EXPECT_FALSE(fs::exists(d / "tuning.png")) << d;
  }
}

// Signatures: PNG magic, "<svg" in the SVG, "%PDF" at the start of the PDF; SVG and PDF of the
// PNG's 3:2 aspect.
void expect_formats(const fs::path& dir, const std::string& name) {
  const std::string png = slurp(dir / (name + ".png"));
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
  const std::string svg = slurp(dir / (name + ".svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(<svg[^>]*viewBox="0 0 ([0-9.]+) ([0-9.]+)")re"))) << name;
  EXPECT_NEAR(std::stod(m[1]) / std::stod(m[2]), 1.5, 1e-3) << name;
  const std::string pdf = slurp(dir / (name + ".pdf"));
  EXPECT_EQ(pdf.substr(0, 4), "%PDF") << name;
  ASSERT_TRUE(std::regex_search(pdf, m, std::regex(R"(/MediaBox\s*\[\s*0 0 ([0-9.]+) ([0-9.]+))"))) << name;
  EXPECT_NEAR(std::stod(m[1]) / std::stod(m[2]), 1.5, 1e-3) << name;
}

TEST_F(PlotFigures, FormatOptionWritesSvgAndPdf) {
  REQUIRE_GNUPLOT();
  const fs::path r = run("affine_adaptive", "run", 0.3);
  ASSERT_EQ(sh(exe() + " plot " + q(r) + " --format pdf,png,svg"), 0);
  for (const char* f : {"tracking", "tracking_error", "accelerations", "tuning"}) expect_formats(r, f);
  for (const auto& e : fs::directory_iterator(r))  // every temporary renamed
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  // The one script redraws each format: PNG by default, the others by fmt.
  const std::string gp = slurp(r / "tracking.gp");
  for (const char* t : {"set terminal pngcairo size 1200,800", "set terminal svg size 1200,800",
                        "set terminal pdfcairo size 16.", "if (!exists(\"fmt\")) fmt = 'png'"})
    EXPECT_NE(gp.find(t), std::string::npos) << t;
  fs::remove(r / "tracking.png");
  fs::remove(r / "tracking.pdf");
  ASSERT_EQ(sh("cd " + q(r) + " && gnuplot tracking.gp && gnuplot -e \"fmt='pdf'\" tracking.gp"), 0);
  EXPECT_TRUE(fs::exists(r / "tracking.png"));
  EXPECT_EQ(slurp(r / "tracking.pdf").substr(0, 4), "%PDF");
  // Only the formats asked for.
  ASSERT_EQ(sh(exe() + " plot --fixed-point '{\"kind\": \"atanh_tanh\", \"D\": 0.3}' --format svg --out " +
               q(dir_ / "fp")), 0);
  EXPECT_TRUE(fs::exists(dir_ / "fp" / "fixed_point.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "fp" / "fixed_point.png"));
  EXPECT_FALSE(fs::exists(dir_ / "fp" / "fixed_point.pdf"));
}

TEST_F(PlotFigures, BadFormatListIsExit2WithNothingWritten) {
  const fs::path r = run("affine_adaptive", "run", 0.2);
  std::set<std::string> before;
  for (const auto& e : fs::directory_iterator(r)) before.insert(e.path().filename().string());
  for (const char* list : {"gif", "png,gif", "png,,svg", "png,png", "", ",", "PNG", "png svg"}) {
    const fs::path err = dir_ / "err.txt";
    EXPECT_EQ(sh(exe() + " plot " + q(r) + " --format '" + list + "'", err), 2) << list;
    const std::string e = slurp(err);
    EXPECT_NE(e.find("--format"), std::string::npos) << list << ": " << e;
    EXPECT_NE(e.find("png, svg, pdf"), std::string::npos) << list << ": " << e;
    EXPECT_EQ(sh(exe() + " plot --fixed-point '{\"kind\": \"atanh_tanh\"}' --out " + q(dir_ / "fp") +
                 " --format '" + list + "'"), 2) << list;
    EXPECT_FALSE(fs::exists(dir_ / "fp")) << list;
  }
  std::set<std::string> after;
  for (const auto& e : fs::directory_iterator(r)) after.insert(e.path().filename().string());
  EXPECT_EQ(before, after);
  // The other commands that draw take the same option, checked the same way.
  EXPECT_EQ(sh(exe() + " accuracy " + q(dir_ / "missing.json") + " --out " + q(dir_ / "acc") + " --format tiff"), 2);
  EXPECT_EQ(sh(exe() + " compare " + q(r) + " --baseline x --format png,tiff"), 2);
  EXPECT_FALSE(fs::exists(dir_ / "acc"));
}

TEST_F(PlotFigures, InlineFixedPointAndFuzzyObjects) {
  REQUIRE_GNUPLOT();
  ASSERT_EQ(sh(exe() + " plot --fixed-point ' {\"kind\": \"tanh_generated\", \"K\": 0.5, \"D\": 0.6}' --out " +
               q(dir_ / "fp")), 0);
  EXPECT_TRUE(fs::exists(dir_ / "fp" / "fixed_point.png"));
  // Ranges fitted to the fixed points (small margin) and to the curves.
  std::vector<double> xs;
  {
    std::ifstream in(dir_ / "fp" / "fixed_point_points.dat");
    std::string line;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') xs.push_back(std::stod(line.substr(0, line.find(','))));
  }
  ASSERT_EQ(xs.size(), 2u);
  const std::string gp = slurp(dir_ / "fp" / "fixed_point.gp");
  const auto xr = xranges(gp);
  ASSERT_EQ(xr.size(), 1u);
  const auto [xa, xb] = xr[0];
  EXPECT_LT(xa, xs.front());
  EXPECT_GT(xb, xs.back());
  const double span = xs.back() - xs.front();
  EXPECT_LE(xs.front() - xa, 0.35 * span + 0.31);
  EXPECT_LE(xb - xs.back(), 0.35 * span + 0.31);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(gp, m, std::regex(R"(set yrange \[([^:\]]+):([^\]]+)\])")));
  const double ya = std::stod(m[1]), yb = std::stod(m[2]);
  double fmin = xa, fmax = xb;  // F and the identity over the drawn x range
  {
    std::ifstream in(dir_ / "fp" / "fixed_point.dat");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      const double x = std::stod(line.substr(0, line.find(',')));
      const std::string y = line.substr(line.find(',') + 1);
      if (x < xa || x > xb || y == "NaN") continue;
      fmin = std::min(fmin, std::stod(y));
      fmax = std::max(fmax, std::stod(y));
    }
  }
  fmin = std::max(fmin, xa - (xb - xa));
  fmax = std::min(fmax, xb + (xb - xa));
  EXPECT_LE(ya, fmin);
  EXPECT_GE(yb, fmax);
  EXPECT_GE(ya, fmin - 0.05 * (fmax - fmin));
  EXPECT_LE(yb, fmax + 0.05 * (fmax - fmin));
  EXPECT_NE(gp.find("set key inside"), std::string::npos);  // no empty margin for the legend

  // Errors in the inline object at its pointers, naming the option; nothing written.
  const fs::path err = dir_ / "err.txt";
  EXPECT_EQ(sh(exe() + " plot --fixed-point '{\"kind\": \"atanh_tanh\", \"Dx\": 0.3}' --out " + q(dir_ / "bad"), err), 2);
  EXPECT_NE(slurp(err).find("/Dx"), std::string::npos) << slurp(err);
  EXPECT_NE(slurp(err).find("--fixed-point"), std::string::npos) << slurp(err);
  EXPECT_EQ(sh(exe() + " plot --fixed-point '{\"kind\": ' --out " + q(dir_ / "bad"), err), 2);
  EXPECT_NE(slurp(err).find("--fixed-point"), std::string::npos) << slurp(err);
  EXPECT_NE(slurp(err).find("invalid JSON"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));

  // --fuzzy promises the same.
  ASSERT_EQ(sh(exe() + " plot --fuzzy '{\"kind\": \"fully_soft\"}' --out " + q(dir_ / "fz")), 0);
  EXPECT_TRUE(fs::exists(dir_ / "fz" / "fuzzy.png"));
  EXPECT_EQ(sh(exe() + " plot --fuzzy '{\"kind\": \"fully_soft\", \"sine\": 1}' --out " + q(dir_ / "bad"), err), 2);
  EXPECT_NE(slurp(err).find("/sine"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  expect_okabe_ito(dir_ / "fp");
  expect_okabe_ito(dir_ / "fz");
}

TEST_F(PlotFigures, PaperFiguresGetTheSameFixes) {
  REQUIRE_GNUPLOT();
  const fs::path paper = dir_ / "paper";
  fs::create_directories(paper / "runs");
  for (const char* m : {"affine", "soft", "fully_soft"})
    for (const char* v : {"nonadaptive", "adaptive"}) {
      const std::string name = std::string(m) + "_" + v;
      const fs::path d = run(name, "tmp_" + name, 0.3);
      fs::rename(d, paper / "runs" / name);
    }
  ASSERT_EQ(sh(exe() + " plot --paper " + q(paper) + " -q --format png,pdf"), 0);
  int tracking = 0;
  for (const auto& e : fs::directory_iterator(paper)) {
    const std::string f = e.path().filename().string();
    if (e.path().extension() != ".gp") continue;
    const std::string stem = e.path().stem().string();
    EXPECT_TRUE(fs::exists(paper / (stem + ".pdf"))) << stem;
    if (f.find("_tracking.gp") == std::string::npos) continue;
    ++tracking;
    expect_tracking_panels(e.path());
    const std::string run_name = stem.substr(6, stem.size() - 6 - 9);  // figNN_<run>_tracking
    const auto [t0, t1] = span_of(paper / "data" / (run_name + ".csv"));
    for (const auto& [a, b] : xranges(slurp(e.path()))) {
      EXPECT_DOUBLE_EQ(a, t0) << f;
      EXPECT_DOUBLE_EQ(b, t1) << f;
    }
  }
  EXPECT_EQ(tracking, 6);
  expect_okabe_ito(paper);
}

}  // namespace
