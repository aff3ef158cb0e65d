// The work-precision figure of an accuracy study (docs/model.md §12, issue 5).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot.hpp>
#include <sgfpt/plot/plot_studies.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

struct Point {
  double wall, rhs, error;
};

std::string study_name(const fs::path& dir) {
  for (const char* f : {"accuracy.json", "study.json"}) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / f, ec)) continue;
    try {
      const nlohmann::json j = read_json(dir / f);
      if (j.is_object() && j.contains("name") && j["name"].is_string()) return j["name"];
    } catch (const PlotInputError&) {
      // the name is a nicety: fall back to the directory's
    }
  }
  return fs::absolute(dir).lexically_normal().filename().string();
}

// The reference's accuracy per mode: reference.json's self-convergence max_difference (the
// reference against itself at rtol / 100), below which no error is resolved. Modes the figure
// does not draw are left out; no reference.json (a hand-made accuracy.csv): none.
struct Floor {
  std::string mode;
  double value;
};

std::vector<Floor> reference_floors(const fs::path& dir, const std::vector<std::string>& modes) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "reference.json", ec)) return {};
  const nlohmann::json j = read_json(dir / "reference.json");  // a broken file is an error
  std::vector<Floor> floors;
  if (!j.is_object() || !j.contains("self_convergence") || !j["self_convergence"].is_array()) return floors;
  for (const nlohmann::json& s : j["self_convergence"]) {
    if (!s.is_object() || !s.contains("max_difference") || !s["max_difference"].is_number()) continue;
    const std::string mode = s.contains("mode") && s["mode"].is_string() ? s["mode"].get<std::string>() : "";
    const double v = s["max_difference"].get<double>();
    if (!(v > 0) || !std::isfinite(v)) continue;
    if (!modes.empty() && std::find(modes.begin(), modes.end(), mode) == modes.end()) continue;
    floors.push_back({mode, v});
  }
  return floors;
}

}  // namespace

bool is_accuracy_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "accuracy.csv", ec);
}

std::vector<Figure> accuracy_figures(const fs::path& dir) {
  const Table t = read_table(dir / "accuracy.csv");
  const size_t integrator = t.require("integrator"), error = t.require("error_max");
  const size_t rhs = t.require("rhs_evaluations"), wall = t.require("wall_time_s");
  const auto mode = t.column("mode");
  // One line per integrator, in order of first appearance; per mode too when there are several.
  std::vector<std::string> modes;
  if (mode)
    for (const auto& r : t.rows)
      if (std::find(modes.begin(), modes.end(), r[*mode]) == modes.end()) modes.push_back(r[*mode]);
  std::vector<std::string> integrators;
  for (const auto& r : t.rows)
    if (std::find(integrators.begin(), integrators.end(), r[integrator]) == integrators.end())
      integrators.push_back(r[integrator]);
  struct Line {
    std::string key;
    size_t integrator, mode;  // colour and point type by integrator, dash by mode
    std::vector<Point> points;
  };
  std::vector<Line> lines;
  bool has_wall = false;  // a study written with --no-timings has none: one panel
  for (const auto& r : t.rows) {
    std::string key = r[integrator];
    if (modes.size() > 1) key += " (" + r[*mode] + ")";
    auto it = std::find_if(lines.begin(), lines.end(), [&](auto& l) { return l.key == key; });
    if (it == lines.end()) {
      const auto index = [](const std::vector<std::string>& v, const std::string& x) {
        return size_t(std::find(v.begin(), v.end(), x) - v.begin());
      };
      it = lines.insert(lines.end(), {key, index(integrators, r[integrator]),
                                      modes.size() > 1 ? index(modes, r[*mode]) : 0, {}});
    }
    const auto w = to_number(r[wall]), n = to_number(r[rhs]), e = to_number(r[error]);
    if (n && e) it->points.push_back({w ? *w : std::numeric_limits<double>::quiet_NaN(), *n, *e});
    has_wall = has_wall || (w && n && e);
  }
  if (lines.empty()) throw PlotInputError(fmt::format("{}: no rows to draw", t.file));
  std::string data = "# one block per line (index i): wall_time_s,rhs_evaluations,error_max\n";
  for (Line& l : lines) {
    std::sort(l.points.begin(), l.points.end(), [](auto& a, auto& b) { return a.rhs < b.rhs; });
    data += "# " + figure_text(l.key) + "\n";
    for (const Point& p : l.points)
      data += fmt::format("{},{},{}\n", number(p.wall), number(p.rhs), number(p.error));
    data += "\n\n";
  }
  // The order-1 and order-4 guides on the evaluations panel: error ∝ N^-p (a fixed step h ∝ 1/N
  // and error ∝ h^p), from the costliest-error corner down to the smallest error drawn.
  double n0 = INFINITY, n1 = 0, e0 = 0, e_min = INFINITY;
  for (const Line& l : lines)
    for (const Point& p : l.points)
      if (p.rhs > 0 && p.error > 0)
        n0 = std::min(n0, p.rhs), n1 = std::max(n1, p.rhs), e0 = std::max(e0, p.error), e_min = std::min(e_min, p.error);
  struct Guide {
    int order;
    double n_end, e_end;
  };
  std::vector<Guide> guides;
  if (n1 > n0 && e0 > e_min)
    for (int order : {1, 4}) {
      const double n_end = std::min(n1, n0 * std::pow(e0 / e_min, 1.0 / order));
      guides.push_back({order, n_end, e0 * std::pow(n_end / n0, -double(order))});
    }
  for (const Guide& g : guides)
    data += fmt::format("# guide: order {0}, error = {1} * (rhs_evaluations / {2})^-{0}\n{3},{2},{1}\n{3},{4},{5}\n\n\n",
                        g.order, number(e0), number(n0), "NaN", number(g.n_end), number(g.e_end));
  const std::vector<Floor> floors = reference_floors(dir, modes);

  // The legend: one entry per line, or with several modes one per integrator (colour, point)
  // and one per mode (dash); in columns, in a strip below the panels.
  const bool factored = modes.size() > 1;
  const size_t entries = factored ? integrators.size() + modes.size() : lines.size();
  const size_t cols = std::min<size_t>(entries, 4), rows = (entries + cols - 1) / cols;
  const double strip = 0.03 + 0.04 * double(rows);
  std::string b = fmt::format(
      "set multiplot title {} noenhanced font ',18'\n"
      "set logscale xy\nset format x '10^{{%L}}'\nset format y '10^{{%L}}'\n"
      "set ylabel 'max_k ||q_k - q_{{ref,k}}||_∞ (rad)'\nunset key\n"
      "set tmargin at screen 0.91\nset bmargin at screen {}\n",
      quote(study_name(dir) + ": work-precision (error versus cost)"), number(strip + 0.1));
  auto dash = [](size_t m) { return m == 0 ? 1 : 4; };  // 2 and 3: the guides and floors
  auto point = [](size_t integ, size_t m) { return 4 + int(integ % 5) * 2 + int(m % 2); };
  auto style = [&](size_t i) {
    return fmt::format("with linespoints pt {} ps 1.5 dt {} lc rgb '{}' title {} noenhanced",
                       point(lines[i].integrator, lines[i].mode), dash(lines[i].mode),
                       kColors[lines[i].integrator % 8], quote(lines[i].key));
  };
  // The floors as labelled horizontal lines on both panels.
  std::string floor_plots;
  for (size_t k = 0; k < floors.size(); ++k) {
    b += fmt::format("set label {} {} at graph 0.02, first {} offset 0,0.6 font ',11' tc rgb '{}' noenhanced\n",
                     k + 1, quote(fmt::format("reference accuracy{}: {:.1e}",
                                              floors[k].mode.empty() ? "" : " (" + floors[k].mode + ")", floors[k].value)),
                     number(floors[k].value), kColors[6]);
    floor_plots += fmt::format(", \\\n  {} with lines dt 3 lw 1.5 lc rgb '{}' notitle", number(floors[k].value), kColors[6]);
  }
  for (int panel = has_wall ? 0 : 1; panel < 2; ++panel) {  // two panels side by side
    b += panel == 0 ? "set xlabel 'wall time (s)'\nset lmargin at screen 0.11\nset rmargin at screen 0.48\n"
         : has_wall ? "set xlabel 'right-hand-side evaluations'\nset lmargin at screen 0.60\n"
                      "set rmargin at screen 0.97\n"
                    : "set xlabel 'right-hand-side evaluations'\nset lmargin at screen 0.11\n"
                      "set rmargin at screen 0.97\n";
    if (panel == 1)
      for (size_t g = 0; g < guides.size(); ++g)
        b += fmt::format("set label {} 'order {}' at {}, {} offset 0.5,-0.3 font ',12' tc rgb '{}'\n", floors.size() + g + 1,
                         guides[g].order, number(guides[g].n_end), number(guides[g].e_end), kColors[6]);
    b += "plot ";
    for (size_t i = 0; i < lines.size(); ++i)
      b += fmt::format("{}'work_precision.dat' index {} using {}:3 {}", i ? ", \\\n  " : "", i,
                       panel == 0 ? 1 : 2, style(i));
    if (panel == 1)
      for (size_t g = 0; g < guides.size(); ++g)
        b += fmt::format(", \\\n  'work_precision.dat' index {} using 2:3 with lines dt 2 lw 1.5 lc rgb '{}' notitle",
                         lines.size() + g, kColors[6]);
    b += floor_plots + "\n";
  }
  // The one legend, under both panels: an empty plot that only has a key.
  b += fmt::format(
      "unset label\nset lmargin at screen 0.02\nset rmargin at screen 0.98\nset tmargin at screen {}\n"
      "set bmargin at screen 0.005\nunset border\nunset tics\nunset xlabel\nunset ylabel\n"
      "unset grid\nunset logscale\nset xrange [0:1]\nset yrange [0:1]\n"
      "set key center center horizontal maxcols {} Left reverse font ',12' samplen 3\nplot ",
      number(strip), cols);
  if (factored) {
    for (size_t i = 0; i < integrators.size(); ++i)
      b += fmt::format("{}NaN with linespoints pt {} ps 1.5 lc rgb '{}' title {} noenhanced", i ? ", \\\n  " : "",
                       point(i, 0), kColors[i % 8], quote(integrators[i]));
    for (size_t m = 0; m < modes.size(); ++m)
      b += fmt::format(", \\\n  NaN with lines dt {} lc rgb '{}' title {} noenhanced", dash(m), kColors[6], quote(modes[m]));
  } else {
    for (size_t i = 0; i < lines.size(); ++i) b += fmt::format("{}NaN {}", i ? ", \\\n  " : "", style(i));
  }
  b += "\n";
  b += "unset multiplot\n";
  return {{"work_precision", b, {{"work_precision.dat", std::move(data)}}}};
}

std::string draw_accuracy_figures(const fs::path& staged, const fs::path& out,
                                  const std::string& gnuplot, const std::vector<std::string>& formats) {
  return draw_study_figures(staged, out, accuracy_figures, "the work-precision figure", gnuplot, formats);
}

}  // namespace sgfpt::plot
