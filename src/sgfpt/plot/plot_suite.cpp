// Suite figures: bars for a list of runs, a heat map for a two-parameter grid, histograms for a
// Monte Carlo study (issue 5).
#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot_studies.hpp>
#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

constexpr const char* kMetrics[] = {"max_abs_error_1", "max_abs_error_2", "rms_error_1",
                                    "rms_error_2"};
constexpr const char* kMetricTitles[] = {"max |e_1|", "max |e_2|", "rms e_1", "rms e_2"};

std::string csv_value(std::optional<double> x) { return x ? number(*x) : "NaN"; }

std::vector<size_t> varied_columns(const Table& t) {
  std::vector<size_t> v;
  for (size_t i = 0; i < t.header.size(); ++i)
    if (!is_metric_column(t.header[i])) v.push_back(i);
  return v;
}

// Distinct values of a column: numerically sorted when all are numbers, else in file order.
std::vector<std::string> distinct(const Table& t, size_t col) {
  std::vector<std::string> v;
  for (const auto& r : t.rows)
    if (std::find(v.begin(), v.end(), r[col]) == v.end()) v.push_back(r[col]);
  if (std::all_of(v.begin(), v.end(), [](const std::string& s) { return to_number(s).has_value(); }))
    std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
      return *to_number(a) < *to_number(b);
    });
  return v;
}

std::string suite_name(const fs::path& dir, const nlohmann::json& suite) {
  if (suite.is_object() && suite.contains("name") && suite["name"].is_string())
    return suite["name"].get<std::string>();
  return fs::absolute(dir).lexically_normal().filename().string();
}

bool ok(const Table& t, const std::vector<std::string>& row) {
  const auto s = t.column("status");
  return !s || row[*s] == "ok";
}

Figure bars(const fs::path& dir, const Table& t, const std::string& name) {
  const size_t run = t.require("run");
  std::vector<size_t> m;
  for (const char* c : kMetrics) m.push_back(t.require(c));
  const auto wall = t.column("wall_time_s");
  std::string data = "# index,label,max_abs_error_1,max_abs_error_2,rms_error_1,rms_error_2,wall_time_s\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    std::string label = r[run];
    if (!ok(t, r)) label += " (" + r[t.require("status")] + ")";
    std::replace(label.begin(), label.end(), ',', ';');
    data += fmt::format("{},{}", i, label);
    for (size_t c : m) data += fmt::format(",{}", csv_value(to_number(r[c])));
    data += fmt::format(",{}\n", csv_value(wall ? to_number(r[*wall]) : std::nullopt));
  }
  write_file_atomically(dir / "metrics.dat", data);
  size_t longest = 0;
  for (const auto& r : t.rows) longest = std::max(longest, r[run].size());
  const bool many = t.rows.size() > 12 || longest * t.rows.size() > 90;  // labels would collide
  std::string b = fmt::format(
      "set multiplot title {} noenhanced font ',18'\n"
      "set lmargin at screen 0.12\nset rmargin at screen 0.80\n"
      "set tmargin at screen 0.91\nset bmargin at screen 0.52\n"
      "set style fill solid 0.85 border -1\nset key outside right top\n"
      "set xrange [-0.6:{}]\nset xtics 1 noenhanced {}\nset format x ''\n",
      quote(name + ": tracking error and cost per run"), number(double(t.rows.size()) - 0.4),
      many ? "rotate by 45 right font ',11'" : "font ',12'");
  b += "set logscale y\nset format y '10^{%L}'\nset ylabel 'tracking error (rad)'\n";
  b += "plot ";
  for (int k = 0; k < 4; ++k)
    b += fmt::format("{}'metrics.dat' using ($1{:+.2f}):{}:(0.18) with boxes lc rgb '{}' title {}",
                     k ? ", \\\n  " : "", -0.3 + 0.2 * k, 3 + k, kColors[k], quote(kMetricTitles[k]));
  b += "\nunset logscale y\nset format y '%.3g'\nset ylabel 'wall time (s)'\nset yrange [0:*]\n"
       "set format x '% g'\nset tmargin at screen 0.47\n"
       "stats 'metrics.dat' using 7 name 'W' nooutput\n"
       "if (W_max > 0) { set ytics 10**floor(log10(W_max/2.5)) }\n";
  b += many ? "set bmargin at screen 0.24\n" : "set bmargin at screen 0.12\n";
  b += "set xlabel 'run'\n";
  b += fmt::format("plot 'metrics.dat' using 1:7:(0.6):xtic(2) with boxes lc rgb '{}' title "
                   "'wall time'\nunset multiplot\n", kColors[4]);
  return {"metrics", b};
}

Figure heatmap(const fs::path& dir, const Table& t, const std::string& name) {
  const std::vector<size_t> v = varied_columns(t);
  const std::vector<std::string> xs = distinct(t, v[0]), ys = distinct(t, v[1]);
  const size_t m1 = t.require("max_abs_error_1"), m2 = t.require("max_abs_error_2");
  std::map<std::pair<size_t, size_t>, std::pair<std::string, std::string>> cells;
  for (const auto& r : t.rows) {
    const size_t ix = size_t(std::find(xs.begin(), xs.end(), r[v[0]]) - xs.begin());
    const size_t iy = size_t(std::find(ys.begin(), ys.end(), r[v[1]]) - ys.begin());
    const auto e1 = to_number(r[m1]), e2 = to_number(r[m2]);
    std::optional<double> e;
    if (ok(t, r) && e1 && e2) e = std::max(*e1, *e2);
    cells[{ix, iy}] = {csv_value(e), e ? fmt::format("{:.1e}", *e) : r[t.require("status")]};
  }
  std::string data = "# ix,iy,max(max_abs_error_1,max_abs_error_2),label\n";
  for (size_t ix = 0; ix < xs.size(); ++ix) {
    for (size_t iy = 0; iy < ys.size(); ++iy) {
      auto it = cells.find({ix, iy});
      data += fmt::format("{},{},{},{}\n", ix, iy, it == cells.end() ? "NaN" : it->second.first,
                          it == cells.end() ? "missing" : it->second.second);
    }
    data += "\n";
  }
  write_file_atomically(dir / "heatmap.dat", data);
  auto tics = [](const std::vector<std::string>& vals) {
    std::string s = "(";
    for (size_t i = 0; i < vals.size(); ++i) s += fmt::format("{}{} {}", i ? ", " : "", quote(vals[i]), i);
    return s + ")";
  };
  std::string b = title_line(name + ": max tracking error, max over t and both joints, per grid point");
  b += "set xlabel " + quote(t.header[v[0]]) + " noenhanced\nset ylabel " + quote(t.header[v[1]]) +
       " noenhanced\n";
  b += "set xtics " + tics(xs) + "\nset ytics " + tics(ys) +
       "\nset xtics noenhanced\nset ytics noenhanced\nunset grid\nunset key\n";
  b += fmt::format("set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n", number(double(xs.size()) - 0.5),
                   number(double(ys.size()) - 0.5));
  b += "set logscale cb\nset format cb '10^{%L}'\nset cblabel 'max tracking error (rad)'\n"
       "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
       "set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '#dddddd' fs solid\n"
       "set style textbox opaque margins 2,2 noborder\n";
  b += "plot 'heatmap.dat' using 1:2:3 with image";
  if (xs.size() * ys.size() <= 100)
    b += ", \\\n  '' using 1:2:4 with labels boxed font ',13' tc rgb 'black'";
  b += "\n";
  return {"heatmap", b};
}

Figure histograms(const fs::path& dir, const Table& t, const std::string& name) {
  std::string data = "# per metric (index 0..3): log10 bin centre,count,bin width\n";
  size_t n_ok = 0;
  for (const auto& r : t.rows) n_ok += ok(t, r) ? 1 : 0;
  std::vector<double> tic_steps;
  for (const char* metric : kMetrics) {
    const size_t c = t.require(metric);
    std::vector<double> logs;
    for (const auto& r : t.rows)
      if (auto x = to_number(r[c]); x && *x > 0.0 && ok(t, r)) logs.push_back(std::log10(*x));
    if (logs.empty()) logs.push_back(0.0), data += "# no data\n";
    const auto [lo, hi] = std::minmax_element(logs.begin(), logs.end());
    const size_t bins = std::clamp<size_t>(size_t(std::sqrt(double(logs.size()))), 5, 40);
    const double width = std::max(*hi - *lo, 1e-3) / double(bins);
    std::vector<size_t> count(bins, 0);
    for (double x : logs) count[std::min(bins - 1, size_t((x - *lo) / width))]++;
    for (size_t i = 0; i < bins; ++i)
      data += fmt::format("{},{},{}\n", number(*lo + width * (double(i) + 0.5)), count[i], number(width));
    data += "\n\n";
    double step = 0.1;  // at most ~6 tics per panel
    for (double s : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0})
      if (step = s; (*hi - *lo + width) / s <= 6.0) break;
    tic_steps.push_back(step);
  }
  write_file_atomically(dir / "histograms.dat", data);
  std::string b = fmt::format(
      "set multiplot layout 2,2 title {} noenhanced font ',18'\n"
      "set style fill solid 0.85 border -1\nset ylabel 'runs'\nset key top right\n",
      quote(fmt::format("{}: distribution of the tracking errors ({} of {} runs ok)", name, n_ok,
                        t.rows.size())));
  for (int k = 0; k < 4; ++k)
    b += fmt::format("set xtics {}\nset xlabel 'log_{{10}} {} (rad)'\nplot 'histograms.dat' index {} "
                     "using 1:2:3 with boxes lc rgb '{}' title {}\n", number(tic_steps[size_t(k)]),
                     kMetricTitles[k], k, kColors[k], quote(kMetricTitles[k]));
  b += "unset multiplot\n";
  return {"histograms", b};
}

}  // namespace

bool is_metric_column(const std::string& n) {
  static const char* known[] = {"run", "block", "sample", "status", "integrator_steps",
                                "rhs_evaluations", "wall_time_s", "message", "t_end"};
  if (std::any_of(std::begin(known), std::end(known), [&](const char* k) { return n == k; })) return true;
  // A per-joint metric `<key>_<j>` of summary.csv, j = 1, 2, … (any joint count).
  return std::any_of(std::begin(suite::kSummaryMetrics), std::end(suite::kSummaryMetrics), [&](const char* k) {
    const std::string_view key(k);
    if (n.size() < key.size() + 2 || !n.starts_with(key) || n[key.size()] != '_' || n[key.size() + 1] == '0')
      return false;
    return std::all_of(n.begin() + static_cast<long>(key.size()) + 1, n.end(),
                       [](char c) { return c >= '0' && c <= '9'; });
  });
}

SuiteShape suite_shape(const Table& t, const nlohmann::json& suite) {
  // The resolved suite.json lists its blocks: "monte_carlo": [] when there is none.
  if (suite.is_object() && suite.contains("monte_carlo") && !suite["monte_carlo"].is_null() &&
      !suite["monte_carlo"].empty() && suite["monte_carlo"] != false)
    return SuiteShape::monte_carlo;
  const std::vector<size_t> v = varied_columns(t);
  if (v.size() != 2) return SuiteShape::list;
  const size_t nx = distinct(t, v[0]).size(), ny = distinct(t, v[1]).size();
  const bool few = nx >= 2 && ny >= 2 && nx <= 25 && ny <= 25 && t.rows.size() <= nx * ny;
  return few ? SuiteShape::grid : SuiteShape::list;
}

bool is_suite_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "summary.csv", ec) && fs::is_regular_file(dir / "suite.json", ec);
}

std::vector<Figure> suite_figures(const fs::path& dir) {
  const Table t = read_table(dir / "summary.csv");
  if (t.rows.empty()) throw PlotInputError(fmt::format("{}: no runs to draw", t.file));
  // Runs without metrics (failed ones) are drawn as gaps and labelled; when no run has any, there
  // is nothing to draw and gnuplot would fail on empty data.
  bool any = false;
  for (const char* c : kMetrics)
    for (const auto& r : t.rows) any = any || to_number(r[t.require(c)]).has_value();
  if (!any) {
    std::map<std::string, size_t> statuses;
    const auto s = t.column("status");
    for (const auto& r : t.rows) ++statuses[s ? r[*s] : "unknown"];
    std::string list;
    for (const auto& [status, n] : statuses) list += fmt::format("{}{} {}", list.empty() ? "" : ", ", n, status);
    throw NothingToDraw(fmt::format("{}: none of its {} runs has metrics ({}); nothing to draw",
                                    t.file, t.rows.size(), list));
  }
  const nlohmann::json suite = read_json(dir / "suite.json");
  const std::string name = suite_name(dir, suite);
  switch (suite_shape(t, suite)) {
    case SuiteShape::grid: return {heatmap(dir, t, name), bars(dir, t, name)};
    case SuiteShape::monte_carlo: return {histograms(dir, t, name)};
    case SuiteShape::list: break;
  }
  return {bars(dir, t, name)};
}

}  // namespace sgfpt::plot
