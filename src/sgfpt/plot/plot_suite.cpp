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

// The drawn metrics, per joint: max_abs_error_1..n, then rms_error_1..n (n from the columns;
// any other metric columns, such as iae_j or effort_j, are left out of the figures).
struct Metric {
  std::string column, title;
};

int joints_of(const Table& t) {
  int n = 0;
  while (t.column(fmt::format("max_abs_error_{}", n + 1))) ++n;
  if (n == 0) t.require("max_abs_error_1");  // throws, naming the file
  return n;
}

std::vector<Metric> metrics_of(const Table& t) {
  const int n = joints_of(t);
  std::vector<Metric> m;
  for (int j = 1; j <= n; ++j) m.push_back({fmt::format("max_abs_error_{}", j), fmt::format("max |e_{}|", j)});
  for (int j = 1; j <= n; ++j) m.push_back({fmt::format("rms_error_{}", j), fmt::format("rms e_{}", j)});
  for (const Metric& x : m) t.require(x.column);
  return m;
}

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
  const std::vector<Metric> metrics = metrics_of(t);
  std::vector<size_t> m;
  std::string data = "# index,label";
  for (const Metric& x : metrics) m.push_back(t.require(x.column)), data += "," + x.column;
  data += ",wall_time_s\n";
  const auto wall = t.column("wall_time_s");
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
  const size_t nb = m.size(), n = nb / 2;
  if (n > 2) b += "set key font ',11' spacing 1 maxcols 1\n";  // 2n entries in one column
  b += "plot ";
  // 2n bars per run side by side in 0.8 of its slot; with more than 4 joints a joint's two bars
  // share its colour, the rms one hatched.
  const double spacing = 0.8 / double(nb);
  for (size_t k = 0; k < nb; ++k) {
    const bool by_joint = n > 4;
    b += fmt::format("{}'metrics.dat' using ($1{}):{}:({}) with boxes {}lc rgb '{}' title {}",
                     k ? ", \\\n  " : "",
                     nb <= 4 ? fmt::format("{:+.2f}", -0.4 + spacing * (double(k) + 0.5))
                             : fmt::format("{:+.4f}", -0.4 + spacing * (double(k) + 0.5)),
                     3 + k, nb <= 4 ? fmt::format("{:.2f}", 0.9 * spacing) : fmt::format("{:.4f}", 0.9 * spacing),
                     by_joint && k >= n ? "fs pattern 4 " : "",
                     by_joint ? kColors[k % n] : kColors[k], quote(metrics[k].title));
  }
  b += "\nunset logscale y\nset format y '%.3g'\nset ylabel 'wall time (s)'\nset yrange [0:*]\n"
       "set format x '% g'\nset tmargin at screen 0.47\n"
       "stats 'metrics.dat' using " + std::to_string(3 + nb) + " name 'W' nooutput\n"
       "if (W_max > 0) { set ytics 10**floor(log10(W_max/2.5)) }\n";
  b += many ? "set bmargin at screen 0.24\n" : "set bmargin at screen 0.12\n";
  b += "set xlabel 'run'\n";
  b += fmt::format("plot 'metrics.dat' using 1:{}:(0.6):xtic(2) with boxes lc rgb '{}' title "
                   "'wall time'\nunset multiplot\n", 3 + nb, kColors[4]);
  return {"metrics", b};
}

Figure heatmap(const fs::path& dir, const Table& t, const std::string& name) {
  const std::vector<size_t> v = varied_columns(t);
  const std::vector<std::string> xs = distinct(t, v[0]), ys = distinct(t, v[1]);
  std::vector<size_t> maxima;  // max_abs_error_1..n
  for (int j = 1; j <= joints_of(t); ++j) maxima.push_back(t.require(fmt::format("max_abs_error_{}", j)));
  std::map<std::pair<size_t, size_t>, std::pair<std::string, std::string>> cells;
  for (const auto& r : t.rows) {
    const size_t ix = size_t(std::find(xs.begin(), xs.end(), r[v[0]]) - xs.begin());
    const size_t iy = size_t(std::find(ys.begin(), ys.end(), r[v[1]]) - ys.begin());
    std::optional<double> e;
    if (ok(t, r)) {
      for (size_t c : maxima) {
        const auto x = to_number(r[c]);
        if (!x) { e.reset(); break; }
        e = std::max(e.value_or(*x), *x);
      }
    }
    cells[{ix, iy}] = {csv_value(e), e ? fmt::format("{:.1e}", *e) : r[t.require("status")]};
  }
  std::string data = maxima.size() == 2 ? "# ix,iy,max(max_abs_error_1,max_abs_error_2),label\n"
                                        : fmt::format("# ix,iy,max(max_abs_error_1..{}),label\n", maxima.size());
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
  std::string b = title_line(name + ": max tracking error, max over t and " +
                             (maxima.size() == 1 ? std::string("the joint") : maxima.size() == 2 ? std::string("both joints") : "all joints") +
                             ", per grid point");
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
  const std::vector<Metric> metrics = metrics_of(t);
  std::string data = fmt::format("# per metric (index 0..{}): log10 bin centre,count,bin width\n", metrics.size() - 1);
  size_t n_ok = 0;
  for (const auto& r : t.rows) n_ok += ok(t, r) ? 1 : 0;
  std::vector<double> tic_steps;
  for (const Metric& metric : metrics) {
    const size_t c = t.require(metric.column);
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
      "set multiplot layout 2,{} title {} noenhanced font ',18'\n"
      "set style fill solid 0.85 border -1\nset ylabel 'runs'\nset yrange [0:*]\nset key top right\n",
      metrics.size() / 2,
      quote(fmt::format("{}: distribution of the tracking errors ({} of {} runs ok)", name, n_ok,
                        t.rows.size())));
  for (size_t k = 0; k < metrics.size(); ++k)
    b += fmt::format("set xtics {}\nset xlabel 'log_{{10}} {} (rad)'\nplot 'histograms.dat' index {} "
                     "using 1:2:3 with boxes lc rgb '{}' title {}\n", number(tic_steps[k]),
                     metrics[k].title, k, kColors[k % 8], quote(metrics[k].title));
  b += "unset multiplot\n";
  return {"histograms", b};
}

}  // namespace

bool is_metric_column(const std::string& n) {
  // The varied columns are JSON pointers ("/controller/..."); every other column (run, status,
  // the per-joint metrics of any n, metrics added later, counts, times) is not varied.
  return !n.starts_with('/');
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
  for (const Metric& c : metrics_of(t))
    for (const auto& r : t.rows) any = any || to_number(r[t.require(c.column)]).has_value();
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
