#include <sgfpt/plot/plot_run.hpp>

#include <fstream>

#include <sgfpt/io/run_writer.hpp>

#include <fmt/format.h>

#include <sgfpt/plot/plot_data.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

// Two stacked panels sharing the time axis, the legends in the right margin.
std::string two_panels(const RunPlot& r, const std::string& what) {
  return fmt::format(
      "set multiplot layout 2,1 title {} noenhanced font ',17'\n"
      "set lmargin at screen 0.12\n"
      "set rmargin at screen 0.76\n"
      "set key outside right top Left reverse\n",
      quote(r.title_prefix + r.label + ": " + what));
}

// "'series.csv' using 't':'q1' with lines lc rgb '#...' title '...'"
std::string curve(const std::string& data, const std::string& using_spec, const char* color,
                  const std::string& title, const std::string& style = "") {
  return fmt::format("{} using {} with lines {} lc rgb '{}' title {}", data, using_spec, style,
                     color, quote(title));
}

std::string metrics_marker(const RunPlot& r) {
  if (r.metrics_from <= 0.0) return "";
  return fmt::format(
      "set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'\n"
      "set label 1 'metrics from t = {0} s' at {0}, graph 0.95 offset 0.5,0 left "
      "tc rgb '#555555'\n",
      number(r.metrics_from));
}

}  // namespace

Figure tracking_figure(const RunPlot& r, const std::string& name) {
  const std::string d = quote(r.data);
  std::string b = two_panels(r, "trajectory tracking");
  b += "set ylabel 'q_j (rad)'\nset format x ''\n";
  b += "plot " + curve(d, "'t':'q1_nom'", kColors[5], "q_1^N nominal", "lw 3.5 dt 2") + ", \\\n  " +
       curve("''", "'t':'q1'", kColors[0], "q_1 realized") + ", \\\n  " +
       curve("''", "'t':'q2_nom'", kColors[4], "q_2^N nominal", "lw 3.5 dt 2") + ", \\\n  " +
       curve("''", "'t':'q2'", kColors[1], "q_2 realized") + "\n";
  b += "set format x '% g'\nset xlabel 't (s)'\nset ylabel 'e_j = q_j^N - q_j (rad)'\n";
  b += "plot " + curve(d, "'t':(column('q1_nom')-column('q1'))", kColors[0], "e_1") +
       ", \\\n  " + curve("''", "'t':(column('q2_nom')-column('q2'))", kColors[1], "e_2") + "\n";
  b += "unset multiplot\n";
  return {name, b};
}

Figure tracking_error_figure(const RunPlot& r, const std::string& name) {
  const std::string d = quote(r.data);
  std::string b = title_line(r.title_prefix + r.label + ": tracking error |q^N - q| (log scale)");
  b += "set logscale y\nset format y '10^{%L}'\nset xlabel 't (s)'\n"
       "set ylabel '|e_j| = |q_j^N - q_j| (rad)'\nset key top right\n";
  b += metrics_marker(r);
  b += "plot " + curve(d, "'t':(abs(column('q1_nom')-column('q1')))", kColors[0], "|e_1|") +
       ", \\\n  " +
       curve("''", "'t':(abs(column('q2_nom')-column('q2')))", kColors[1], "|e_2|") + "\n";
  return {name, b};
}

Figure accelerations_figure(const RunPlot& r, const std::string& name) {
  const std::string d = quote(r.data);
  std::string b = two_panels(r, "accelerations: desired, deformed, realized");
  for (int j = 1; j <= 2; ++j) {
    if (j == 1) b += "set format x ''\n";
    else b += "set format x '% g'\nset xlabel 't (s)'\n";
    b += fmt::format("set ylabel 'joint {} (rad/s^2)'\n", j);
    b += "plot " +
         curve(d, fmt::format("'t':'ddq{}_des'", j), kColors[6], fmt::format("ddq_{}^{{Des}}", j),
               "lw 3") + ", \\\n  " +
         curve("''", fmt::format("'t':'ddq{}_def'", j), kColors[0],
               fmt::format("ddq_{}^{{Def}} (r)", j), "lw 1.5") + ", \\\n  " +
         curve("''", fmt::format("'t':'ddq{}_real'", j), kColors[1],
               fmt::format("ddq_{}^{{Real}} (f)", j), "lw 1 dt 2") + "\n";
  }
  b += "unset multiplot\n";
  return {name, b};
}

Figure tuning_figure(const RunPlot& r, const std::string& name) {
  const std::string d = quote(r.data);
  std::string b = two_panels(r, "tuned parameters and forgetting buffer");
  b += "set format x ''\nset ylabel 'α_j (s^2/rad)'\nset yrange [0:*]\n";
  b += "plot " + curve(d, "'t':'alpha1'", kColors[0], "α_1") + ", \\\n  " +
       curve("''", "'t':'alpha2'", kColors[1], "α_2") + "\n";
  b += "set format x '% g'\nset xlabel 't (s)'\nset ylabel 'buffer b_j (rad^2/s^4)'\n";
  // The buffer's start-up transient is orders of magnitude larger than its later content: the
  // y range is that of t >= 10 % of the run, so that the negative excursions stay visible.
  b += fmt::format(
      "set yrange [*:*]\nstats {0} using 't' name 'T' nooutput\n"
      "stats {0} using (column('t') >= 0.1*T_max ? column('buffer1') : NaN) name 'B1' nooutput\n"
      "stats {0} using (column('t') >= 0.1*T_max ? column('buffer2') : NaN) name 'B2' nooutput\n"
      "lo = B1_min < B2_min ? B1_min : B2_min; hi = B1_max > B2_max ? B1_max : B2_max\n"
      "if (hi > lo) {{ pad = 0.08*(hi - lo); set yrange [lo - pad:hi + pad]; "
      "set style textbox opaque noborder; "
      "set label 2 'start-up transient clipped' at graph 0.01, graph 0.92 left front boxed "
      "tc rgb '#555555' }} else {{ set yrange [lo - 1:hi + 1] }}\n"
      "set format y '%.1t×10^{{%T}}'\n",
      d);
  b += "plot " + curve(d, "'t':'buffer1'", kColors[2], "b_1") + ", \\\n  " +
       curve("''", "'t':'buffer2'", kColors[3], "b_2") + "\n";
  b += "unset multiplot\n";
  return {name, b};
}

bool is_run_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "series.csv", ec) && fs::is_regular_file(dir / "summary.json", ec) &&
         fs::is_regular_file(dir / "experiment.json", ec);
}

RunPlot run_plot_of(const fs::path& dir) {
  if (!is_run_dir(dir)) {
    throw PlotInputError(fmt::format(
        "{} is not a run directory (series.csv, summary.json, experiment.json)", dir.string()));
  }
  const nlohmann::json e = read_json(dir / "experiment.json");
  RunPlot r;
  if (e.is_object() && e.contains("name") && e["name"].is_string()) r.label = e["name"];
  else r.label = dir.filename().string();
  if (e.is_object() && e.contains("metrics") && e["metrics"].is_object() &&
      e["metrics"].contains("from") && e["metrics"]["from"].is_number())
    r.metrics_from = e["metrics"]["from"];
  return r;
}

std::vector<Figure> run_figures(const fs::path& dir) {
  const RunPlot r = run_plot_of(dir);
  if (!has_data_row(dir / "series.csv")) {  // gnuplot would fail on it with its own message
    const nlohmann::json s = read_json(dir / "summary.json");
    std::string why;
    if (s.is_object() && s.contains("status") && s["status"].is_string() && s["status"] != "ok") {
      why = fmt::format(" (the run ended '{}' before its first row", s["status"].get<std::string>());
      if (s.contains("message") && s["message"].is_string() && !s["message"].get<std::string>().empty())
        why += ": " + s["message"].get<std::string>();
      why += ")";
    }
    throw NothingToDraw(fmt::format("{}: no data rows{}; nothing to draw",
                                    (dir / "series.csv").string(), why));
  }
  // The figures draw the pendulum's fpt columns; another plant or law has other columns (its
  // figures are not drawn yet), so nothing is written for it.
  std::ifstream in(dir / "series.csv");
  std::string header;
  std::getline(in, header);
  if (header != kSeriesHeader) {
    if (header.size() > 200) header = header.substr(0, 200) + "…";
    throw NothingToDraw(fmt::format(
        "{}: the run figures draw the pendulum under the law fpt (columns {}); this run has "
        "the columns {}; nothing to draw",
        (dir / "series.csv").string(), kSeriesHeader, header));
  }
  return {tracking_figure(r), tracking_error_figure(r), accelerations_figure(r), tuning_figure(r)};
}

}  // namespace sgfpt::plot
