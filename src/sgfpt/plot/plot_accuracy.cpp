// The work-precision figure of an accuracy study (docs/model.md §12, issue 5).
#include <algorithm>
#include <exception>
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
    data += "# " + l.key + "\n";
    for (const Point& p : l.points)
      data += fmt::format("{},{},{}\n", number(p.wall), number(p.rhs), number(p.error));
    data += "\n\n";
  }
  write_file_atomically(dir / "work_precision.dat", data);

  const double legend_top = 0.04 + 0.045 * double((lines.size() + 1) / 2);  // 2 columns
  std::string b = fmt::format(
      "set multiplot title {} noenhanced font ',18'\n"
      "set logscale xy\nset format x '10^{{%L}}'\nset format y '10^{{%L}}'\n"
      "set ylabel 'max_k ||q_k - q_{{ref,k}}||_∞ (rad)'\nunset key\n"
      "set tmargin at screen 0.91\nset bmargin at screen {}\n",
      quote(study_name(dir) + ": work-precision (error versus cost)"), number(legend_top + 0.12));
  auto style = [&](size_t i) {
    return fmt::format("with linespoints pt {} ps 1.5 dt {} lc rgb '{}' title {} noenhanced",
                       4 + int(lines[i].integrator % 5) * 2 + int(lines[i].mode % 2),
                       lines[i].mode + 1, kColors[lines[i].integrator % 8], quote(lines[i].key));
  };
  for (int panel = has_wall ? 0 : 1; panel < 2; ++panel) {  // two panels side by side
    b += panel == 0 ? "set xlabel 'wall time (s)'\nset lmargin at screen 0.11\nset rmargin at screen 0.48\n"
         : has_wall ? "set xlabel 'right-hand-side evaluations'\nset lmargin at screen 0.60\n"
                      "set rmargin at screen 0.97\n"
                    : "set xlabel 'right-hand-side evaluations'\nset lmargin at screen 0.11\n"
                      "set rmargin at screen 0.97\n";
    b += "plot ";
    for (size_t i = 0; i < lines.size(); ++i)
      b += fmt::format("{}'work_precision.dat' index {} using {}:3 {}", i ? ", \\\n  " : "", i,
                       panel == 0 ? 1 : 2, style(i));
    b += "\n";
  }
  // The one legend, in two columns under both panels: an empty plot that only has a key.
  b += fmt::format(
      "set lmargin at screen 0.02\nset rmargin at screen 0.98\nset tmargin at screen {}\n"
      "set bmargin at screen 0.01\nunset border\nunset tics\nunset xlabel\nunset ylabel\n"
      "unset grid\nunset logscale\nset xrange [0:1]\nset yrange [0:1]\n"
      "set key center center horizontal maxcols 2 Left reverse font ',13'\nplot ",
      number(legend_top));
  for (size_t i = 0; i < lines.size(); ++i) b += fmt::format("{}NaN {}", i ? ", \\\n  " : "", style(i));
  b += "\n";
  b += "unset multiplot\n";
  return {{"work_precision", b}};
}

std::string draw_accuracy_figures(const fs::path& staged, const fs::path& out,
                                  const std::string& gnuplot, const std::vector<std::string>& formats) {
  const fs::path& d = staged;
  std::string figure_problem;
  try {
    plot::draw(d, plot::accuracy_figures(d), gnuplot, formats);
  } catch (const plot::GnuplotMissing& e) {
    figure_problem = fmt::format("{} The data are written; draw the figure later with "
                                 "`sgfpt plot {}`.", e.what(), out.string());
  } catch (const std::exception& e) {  // PlotInputError, IoError from gnuplot: keep the data
    figure_problem = fmt::format("the work-precision figure was not drawn: {}", e.what());
  }
  return figure_problem;
}

}  // namespace sgfpt::plot
