// Overlay figures of several runs: tracking errors and torques (docs/cli.md `plot --overlay`).
#include <sgfpt/plot/plot_overlay.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_run_parts.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

std::string law_label(const RunPlot& r) {
  if (r.law == "fpt" && !r.adaptation.empty()) return "fpt/" + r.adaptation;
  return r.law;
}

std::vector<std::string> overlay_labels(const std::vector<RunPlot>& runs,
                                        const std::vector<fs::path>& dirs) {
  std::vector<std::string> laws, labels;
  for (const RunPlot& r : runs) laws.push_back(law_label(r));
  for (size_t k = 0; k < runs.size(); ++k) {
    if (std::count(laws.begin(), laws.end(), laws[k]) == 1) {
      labels.push_back(laws[k]);
      continue;
    }
    std::string name = runs[k].label;
    if (name.empty() && k < dirs.size()) name = fs::absolute(dirs[k]).lexically_normal().filename().string();
    labels.push_back(fmt::format("{} ({})", name, laws[k]));
  }
  // Counted on the labels before any suffix: every member of a repeated group gets its " #k".
  const std::vector<std::string> plain = labels;
  std::map<std::string, int> seen;
  for (std::string& l : labels)
    if (std::count(plain.begin(), plain.end(), l) > 1) l += fmt::format(" #{}", ++seen[l]);
  return labels;
}

namespace {

// t, e1..en, Q1..Qn of one run as CSV (NaN where a value is missing).
std::string overlay_data(const fs::path& series, int n) {
  const Table t = read_table(series);
  std::vector<size_t> q, nom, torque;
  for (int j = 1; j <= n; ++j) {
    q.push_back(t.require(fmt::format("q{}", j)));
    nom.push_back(t.require(fmt::format("q{}_nom", j)));
    torque.push_back(t.require(fmt::format("Q{}", j)));
  }
  const size_t time = t.require("t");
  std::string s = "t";
  for (int j = 1; j <= n; ++j) s += fmt::format(",e{}", j);
  for (int j = 1; j <= n; ++j) s += fmt::format(",Q{}", j);
  s += "\n";
  const auto value = [](std::optional<double> x) { return x ? number(*x) : std::string("NaN"); };
  for (const auto& row : t.rows) {
    io::throw_if_interrupted(kDrawing);  // a series of millions of rows
    s += value(to_number(row[time]));
    for (size_t j = 0; j < q.size(); ++j) {
      const auto a = to_number(row[nom[j]]), b = to_number(row[q[j]]);
      s.append(",").append(value(a && b ? std::optional<double>(*a - *b) : std::nullopt));
    }
    for (size_t c : torque) s.append(",").append(value(to_number(row[c])));  // (GCC 12: no "," + s)
    s += "\n";
  }
  return s;
}

// Smaller tic labels when the panels are short.
std::string small(int n) { return n > 3 ? "set tics font ',10'\nset ylabel font ',12'\n" : ""; }

std::string data_file(size_t k) { return fmt::format("overlay_{}.csv", k + 1); }

Figure error_figure(const std::vector<std::string>& labels, int n, const std::string& xrange) {
  std::string b = fmt::format(
      "set multiplot layout {},2 margins 0.115,0.965,0.09,0.92 spacing 0.1,{} title {} noenhanced "
      "font ',17'\n{}{}",
      n, n > 3 ? "0.025" : "0.05", quote(fmt::format("tracking error e_j = q_j^N - q_j of {} runs", labels.size())),
      small(n), xrange);
  for (int j = 1; j <= n; ++j) {
    const bool last = j == n;
    b += last ? "set format x '% g'\nset xlabel 't (s)'\n" : "set format x ''\nunset xlabel\n";
    for (const bool log : {false, true}) {
      // With many rows the log panels show every other decade, so that the labels do not touch.
      if (log) b += fmt::format("set logscale y\nset format y '10^{{%L}}'\nset ytics {}\n", n > 3 ? "100" : "autofreq");
      else b += "unset logscale y\nset format y '% g'\nset ytics autofreq\n";
      if (!log) {  // the linear panel in a unit scaled to joint j's errors of all runs
        b += "emax = 0\n";
        for (size_t k = 0; k < labels.size(); ++k)
          b += fmt::format("stats [*:*][*:*] {} using (v = abs(column('e{}')), emax = (v > emax ? v : emax), 0) "
                           "nooutput\n", quote(data_file(k)), j);
        b += parts::error_unit();
        b += fmt::format("set ylabel sprintf('e_{} (%s)', eunit)\n", j);
      } else {
        b += fmt::format("set ylabel '|e_{}| (rad)'\n", j);
      }
      // The legend once, in the log panel of joint 1 (its top right is where the errors have
      // decayed); the other panels have none.
      const bool legend = j == 1 && log;
      b += legend ? "set key top right opaque box font ',12' noenhanced\n" : "unset key\n";
      b += "plot ";
      for (size_t k = 0; k < labels.size(); ++k) {
        const std::string spec = log ? fmt::format("'t':(abs(column('e{}')))", j)
                                     : fmt::format("'t':(escale*column('e{}'))", j);
        const std::string title = legend ? "title " + quote(labels[k]) : std::string("notitle");
        b += fmt::format("{}{} using {} with lines lw 1.5 lc rgb '{}' {}", k ? ", \\\n  " : "",
                         quote(data_file(k)), spec, parts::colour(int(k) + 1), title);
      }
      b += "\n";
    }
  }
  b += "unset multiplot\n";
  return {"overlay_error", b};
}

Figure torque_figure(const std::vector<std::string>& labels, int n, const std::string& xrange) {
  std::string b = fmt::format(
      "set multiplot layout {},1 margins 0.12,0.76,0.09,0.92 spacing 0,{} title {} noenhanced "
      "font ',17'\n{}"
      "set key outside right top Left reverse noenhanced\n{}",
      n, n > 3 ? "0.025" : "0.05", quote(fmt::format("torque Q_j of {} runs", labels.size())), small(n),
      xrange);
  for (int j = 1; j <= n; ++j) {
    b += parts::x_axis(j - 1, n);
    if (j == 2) b += "unset key\n";  // the legend once, beside joint 1's panel
    b += fmt::format("set ylabel 'Q_{} (N·m)'\n", j);
    b += "plot ";
    for (size_t k = 0; k < labels.size(); ++k)
      b += fmt::format("{}{} using 't':'Q{}' with lines lw 1.5 lc rgb '{}' {}", k ? ", \\\n  " : "",
                       quote(data_file(k)), j, parts::colour(int(k) + 1),
                       j == 1 ? "title " + quote(labels[k]) : std::string("notitle"));
    b += "\n";
  }
  b += "unset multiplot\n";
  return {"overlay_torque", b};
}

}  // namespace

std::vector<Figure> prepare_overlay(const std::vector<fs::path>& dirs) {
  if (dirs.size() < 2)
    throw PlotInputError(fmt::format("--overlay draws two or more runs; {} given", dirs.size()));
  if (dirs.size() > 7)
    throw PlotInputError(fmt::format(
        "--overlay draws at most 7 runs (one colour each of a colour-blind-safe palette); {} given",
        dirs.size()));
  std::vector<RunPlot> runs;
  for (const fs::path& d : dirs) {
    runs.push_back(run_plot_of(d));
    if (!has_data_row(d / "series.csv"))
      throw NothingToDraw(fmt::format("{}: no data rows; nothing to draw", (d / "series.csv").string()));
  }
  for (size_t k = 1; k < runs.size(); ++k)
    if (runs[k].joints != runs[0].joints)
      throw PlotInputError(fmt::format(
          "--overlay draws runs of plants with the same joint count: {} has {} joint{}, {} has {}",
          dirs[0].string(), runs[0].joints, runs[0].joints == 1 ? "" : "s", dirs[k].string(),
          runs[k].joints));
  const int n = runs[0].joints;
  std::vector<DataFile> data;  // both figures read them: written with the first
  for (size_t k = 0; k < dirs.size(); ++k) data.push_back({data_file(k), overlay_data(dirs[k] / "series.csv", n)});
  const std::vector<std::string> labels = overlay_labels(runs, dirs);
  // One time axis for all: from the earliest start to the latest end of the runs' data.
  RunPlot all;
  for (const RunPlot& r : runs) {
    if (!r.span) continue;
    if (!all.span) all.span = r.span;
    all.span->first = std::min(all.span->first, r.span->first);
    all.span->second = std::max(all.span->second, r.span->second);
  }
  const std::string xrange = parts::time_range(all);
  std::vector<Figure> figures{error_figure(labels, n, xrange), torque_figure(labels, n, xrange)};
  figures.front().data = std::move(data);
  return figures;
}

}  // namespace sgfpt::plot
