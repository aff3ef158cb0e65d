// Suite figures, one set per block (docs/suites.md, "Figures"): bars per run for the listed
// experiments and grids, histograms for grids and Monte Carlo blocks, box plots for Monte Carlo
// blocks, a heat map for two-parameter grids (plot_suite_heatmap.cpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot_compare_figures.hpp>
#include <sgfpt/plot/plot_studies.hpp>
#include <sgfpt/plot/plot_suite_parts.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
using namespace suite_parts;
namespace fs = std::filesystem;

namespace suite_parts {

namespace {

int joints_of(const Table& t) {
  int n = 0;
  while (t.column(fmt::format("max_abs_error_{}", n + 1))) ++n;
  if (n == 0) t.require("max_abs_error_1");  // throws, naming the file
  return n;
}

// A block list of suite.json ("grid" or "monte_carlo"): an array of blocks, or one block.
void listed(const nlohmann::json& suite, const char* key, Block::Kind kind, const char* default_name,
            std::map<std::string, Block>& out) {
  if (!suite.is_object() || !suite.contains(key)) return;
  const nlohmann::json& v = suite[key];
  for (const nlohmann::json& b : v.is_array() ? v : nlohmann::json::array({v})) {
    if (!b.is_object()) continue;
    Block block;
    block.kind = kind;
    block.name = b.contains("name") && b["name"].is_string() ? b["name"].get<std::string>() : default_name;
    if (b.contains("parameters") && b["parameters"].is_object())
      for (const auto& [pointer, _] : b["parameters"].items()) block.parameters.push_back(pointer);
    out[block.name] = block;
  }
}

}  // namespace

std::vector<Metric> metrics_of(const Table& t) {
  const int n = joints_of(t);
  std::vector<Metric> m;
  for (int j = 1; j <= n; ++j) m.push_back({fmt::format("max_abs_error_{}", j), fmt::format("max |e_{}|", j)});
  for (int j = 1; j <= n; ++j) m.push_back({fmt::format("rms_error_{}", j), fmt::format("rms e_{}", j)});
  for (const Metric& x : m) t.require(x.column);
  return m;
}

bool ok(const Table& t, const std::vector<std::string>& row) {
  const auto s = t.column("status");
  return !s || row[*s] == "ok";
}

std::vector<std::string> distinct(const Table& t, size_t col, const std::vector<size_t>& rows) {
  std::vector<std::string> v;
  for (size_t r : rows) {
    throw_if_interrupted(kDrawing);  // a million rows, a thousand values: seconds
    if (std::find(v.begin(), v.end(), t.rows[r][col]) == v.end()) v.push_back(t.rows[r][col]);
  }
  if (std::all_of(v.begin(), v.end(), [](const std::string& s) { return to_number(s).has_value(); }))
    std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) { return *to_number(a) < *to_number(b); });
  return v;
}

std::vector<Block> blocks_of(const Table& t, const nlohmann::json& suite) {
  std::map<std::string, Block> known;
  listed(suite, "grid", Block::Kind::grid, "grid", known);
  listed(suite, "monte_carlo", Block::Kind::monte_carlo, "mc", known);
  const auto col = t.column("block");
  std::vector<Block> blocks;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    throw_if_interrupted(kDrawing);
    const std::string name = col ? t.rows[r][*col] : "all";
    auto it = std::find_if(blocks.begin(), blocks.end(), [&](const Block& b) { return b.name == name; });
    if (it == blocks.end()) {
      Block b = known.count(name) ? known.at(name) : Block{};
      b.name = name;
      // A pointer summary.csv lacks (a hand-edited file) cannot be drawn against.
      std::erase_if(b.parameters, [&](const std::string& p) { return !t.column(p); });
      it = blocks.insert(blocks.end(), b);
    }
    it->rows.push_back(r);
    it->ok += ok(t, t.rows[r]) ? 1 : 0;
  }
  return blocks;
}

}  // namespace suite_parts

namespace {

std::string csv_value(std::optional<double> x) { return x ? number(*x) : "NaN"; }

std::string suite_name(const fs::path& dir, const nlohmann::json& suite) {
  if (suite.is_object() && suite.contains("name") && suite["name"].is_string())
    return suite["name"].get<std::string>();
  return fs::absolute(dir).lexically_normal().filename().string();
}

std::string counts(const Block& b) { return fmt::format("{} of {} runs ok", b.ok, b.rows.size()); }

// The errors per run, log y. A grid's runs are labelled by their parameter values (the x label
// names the parameters), the listed experiments by their run ids. Wall time is left out: it is
// the machine's, not the controller's (summary.csv keeps it).
Figure bars(const Table& t, const Block& block, const std::string& suite) {
  const std::string name = block.name + "_metrics";
  const size_t run = t.require("run");
  const std::vector<Metric> metrics = metrics_of(t);
  const bool by_values = block.kind == Block::Kind::grid && !block.parameters.empty();
  std::vector<size_t> params;
  for (const std::string& p : block.parameters) params.push_back(t.require(p));
  std::string data = "# index,label";
  for (const Metric& x : metrics) data += "," + x.column;
  data += "\n";
  size_t longest = 0;
  std::vector<std::string> labels;  // the x tics: the values "v1, v2", or the run id
  for (size_t i = 0; i < block.rows.size(); ++i) {
    throw_if_interrupted(kDrawing);
    const auto& r = t.rows[block.rows[i]];
    std::string label;
    if (by_values)
      for (size_t k = 0; k < params.size(); ++k) label += (k ? ", " : "") + r[params[k]];
    else
      label = r[run];
    if (!ok(t, r)) label += " (" + r[t.require("status")] + ")";
    label = figure_text(label);  // as drawn: its length decides whether the labels are turned
    longest = std::max(longest, label.size());
    labels.push_back(label);
    data += fmt::format("{},{}", i, dat_field(label));  // one field of one row, whatever the value holds
    for (const Metric& m : metrics) data += fmt::format(",{}", csv_value(to_number(r[t.require(m.column)])));
    data += "\n";
  }
  const size_t n_runs = block.rows.size();
  const bool many = n_runs > 12 || longest * n_runs > 90;  // labels would collide side by side
  std::string tics;  // at each run's slot centre; every k-th one of many runs, so they do not overlap
  const size_t every = std::max<size_t>(1, (n_runs + 39) / 40);
  for (size_t i = 0; i < n_runs; i += every) tics += fmt::format("{}{} {}", tics.empty() ? "" : ", ", quote(labels[i]), i);
  std::string xlabel = "run";
  if (by_values) {
    xlabel.clear();
    for (size_t k = 0; k < block.parameters.size(); ++k)
      xlabel += (k ? ", " : "") + parameter_label(block.parameters[k]);
  }
  std::string b = title_line(fmt::format("{}, block {}: tracking error per run ({})", suite, block.name, counts(block)));
  b += fmt::format(
      "set style fill solid 0.85 border -1\nset key outside right top\n"
      "set xrange [-0.6:{}]\nset xtics ({}) noenhanced {}\nset xlabel {} noenhanced\n"
      "set logscale y\nset format y '10^{{%L}}'\nset ylabel 'tracking error (rad)'\n",
      number(double(n_runs) - 0.4), tics, many ? "rotate by 45 right font ',12'" : "font ',13'", quote(xlabel));
  const size_t nb = metrics.size(), n = nb / 2;
  if (n > 2) b += "set key font ',11' spacing 1 maxcols 1\n";  // 2n entries in one column
  b += "plot ";
  // 2n bars per run side by side in 0.8 of its slot; with more than 4 joints a joint's two bars
  // share its colour, the rms one hatched.
  const double spacing = 0.8 / double(nb);
  for (size_t k = 0; k < nb; ++k) {
    const bool by_joint = n > 4;
    b += fmt::format("{}{} using ($1{:+.4f}):{}:({:.4f}) with boxes {}lc rgb '{}' title {}", k ? ", \\\n  " : "",
                     quote(name + ".dat"), -0.4 + spacing * (double(k) + 0.5), 3 + k, 0.9 * spacing,
                     by_joint && k >= n ? "fs pattern 4 " : "",
                     by_joint ? kColors[k % n] : kColors[k % 7], quote(metrics[k].title));
  }
  b += "\n";
  return {name, b, {{name + ".dat", std::move(data)}}};
}

// Histograms of the log10 of each metric over the block's ok runs; counts from 0.
Figure histograms(const Table& t, const Block& block, const std::string& suite) {
  const std::string name = block.name + "_histograms";
  const std::vector<Metric> metrics = metrics_of(t);
  std::string data = fmt::format("# block {}, per metric (index 0..{}): log10 bin centre,count,bin width\n",
                                 figure_text(block.name), metrics.size() - 1);
  struct Range {
    double lo, hi, step;
  };
  std::vector<Range> ranges;
  for (const Metric& metric : metrics) {
    const size_t c = t.require(metric.column);
    std::vector<double> logs;
    for (size_t r : block.rows) {
      throw_if_interrupted(kDrawing);
      if (auto x = to_number(t.rows[r][c]); x && *x > 0.0 && ok(t, t.rows[r])) logs.push_back(std::log10(*x));
    }
    if (logs.empty()) logs.push_back(0.0), data += "# no data\n";
    const auto [lo, hi] = std::minmax_element(logs.begin(), logs.end());
    const size_t bins = std::clamp<size_t>(size_t(std::sqrt(double(logs.size()))), 5, 40);
    const double width = std::max(*hi - *lo, 1e-3) / double(bins);
    std::vector<size_t> count(bins, 0);
    for (double x : logs) count[std::min(bins - 1, size_t((x - *lo) / width))]++;
    for (size_t i = 0; i < bins; ++i)
      data += fmt::format("{},{},{}\n", number(*lo + width * (double(i) + 0.5)), count[i], number(width));
    data += "\n\n";
    // The x range: the bins and half a bin either side; about five tics over it (1, 2 or 5
    // times a power of ten, however narrow the spread of a Monte Carlo block).
    const double span = *hi - *lo + 2 * width, p = std::pow(10.0, std::floor(std::log10(span / 5)));
    double step = 10 * p;
    for (double m : {1.0, 2.0, 5.0})
      if (span / (m * p) <= 6.0) {
        step = m * p;
        break;
      }
    ranges.push_back({*lo - width, *hi + width, step});
  }
  std::string b = fmt::format(
      "set multiplot layout 2,{} title {} noenhanced font ',18'\n"
      "set style fill solid 0.85 border -1\nset ylabel 'runs'\nset yrange [0:*]\nset offsets 0, 0, graph 0.12, 0\n"
      "set key top right\nset format x '%.4g'\n",
      metrics.size() / 2,
      quote(fmt::format("{}, block {}: distribution of the tracking errors ({})", suite, block.name, counts(block))));
  for (size_t k = 0; k < metrics.size(); ++k)
    b += fmt::format("set xrange [{}:{}]\nset xtics {}\nset xlabel 'log_{{10}} {} (rad)'\nplot {} index {} "
                     "using 1:2:3 with boxes lc rgb '{}' title {}\n", number(ranges[k].lo), number(ranges[k].hi),
                     number(ranges[k].step), metrics[k].title, quote(name + ".dat"), k, kColors[k % 7],
                     quote(metrics[k].title));
  b += "unset multiplot\n";
  return {name, b, {{name + ".dat", std::move(data)}}};
}

// Box plots of a Monte Carlo block: the compare figure's distributions (type-7 quantiles) over
// this block alone.
Figure boxplots(const Table& t, const Block& block, const std::string& suite) {
  const std::string name = block.name + "_boxplots";
  std::vector<compare_parts::MetricColumn> columns;
  for (const compare_parts::MetricColumn& m : compare_parts::metric_columns(t))
    if (m.metric == "max_abs_error" || m.metric == "rms_error") columns.push_back(m);
  compare_parts::Distributions d = compare_parts::distributions(
      t, t.require("status"), {block.name}, {block.rows}, columns, name,
      fmt::format("{}, block {} ({}): box q25-q75, median, whiskers p5-p95, circles min and max", suite,
                  block.name, counts(block)));
  d.figure.data.push_back({name + ".dat", std::move(d.data)});
  return d.figure;
}

}  // namespace

bool is_metric_column(const std::string& n) {
  // The varied columns are JSON pointers ("/controller/..."); every other column (run, status,
  // the per-joint metrics of any n, metrics added later, counts, times) is not varied.
  return !n.starts_with('/');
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
  std::vector<Figure> figures;
  for (const Block& b : blocks_of(t, suite)) {
    bool values = false;  // a block without any metric value has nothing to draw; the others do
    for (const Metric& c : metrics_of(t))
      for (size_t r : b.rows) values = values || (ok(t, t.rows[r]) && to_number(t.rows[r][t.require(c.column)]));
    if (!values) continue;
    switch (b.kind) {
      case Block::Kind::experiments:
        figures.push_back(bars(t, b, name));
        break;
      case Block::Kind::grid: {
        const bool two = b.parameters.size() == 2 && distinct(t, t.require(b.parameters[0]), b.rows).size() >= 2 &&
                         distinct(t, t.require(b.parameters[1]), b.rows).size() >= 2;
        if (two) figures.push_back(heatmap(t, b, name));
        figures.push_back(bars(t, b, name));
        figures.push_back(histograms(t, b, name));
        break;
      }
      case Block::Kind::monte_carlo:
        figures.push_back(histograms(t, b, name));
        figures.push_back(boxplots(t, b, name));
        break;
    }
  }
  return figures;
}

}  // namespace sgfpt::plot
