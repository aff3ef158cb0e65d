// The work-precision figure of an accuracy study (SPEC 12, issue 5).
#include <algorithm>

#include <fmt/format.h>

#include "experiment/plot_studies.hpp"
#include "experiment/run_writer.hpp"

namespace sgfpt::experiment::plot {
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
  std::vector<std::pair<std::string, std::vector<Point>>> lines;
  for (const auto& r : t.rows) {
    std::string key = r[integrator];
    if (modes.size() > 1) key += " (" + r[*mode] + ")";
    auto it = std::find_if(lines.begin(), lines.end(), [&](auto& l) { return l.first == key; });
    if (it == lines.end()) it = lines.insert(lines.end(), {key, {}});
    const auto w = to_number(r[wall]), n = to_number(r[rhs]), e = to_number(r[error]);
    if (w && n && e) it->second.push_back({*w, *n, *e});
  }
  if (lines.empty()) throw PlotInputError(fmt::format("{}: no rows to draw", t.file));
  std::string data = "# one block per line (index i): wall_time_s,rhs_evaluations,error_max\n";
  for (auto& [key, points] : lines) {
    std::sort(points.begin(), points.end(), [](auto& a, auto& b) { return a.rhs < b.rhs; });
    data += "# " + key + "\n";
    for (const Point& p : points)
      data += fmt::format("{},{},{}\n", number(p.wall), number(p.rhs), number(p.error));
    data += "\n\n";
  }
  write_file_atomically(dir / "work_precision.dat", data);

  std::string b = fmt::format(
      "set multiplot layout 1,2 title {} noenhanced font ',18'\n"
      "set logscale xy\nset format x '10^{{%L}}'\nset format y '10^{{%L}}'\n"
      "set ylabel 'max_k ||q_k - q_{{ref,k}}||_∞ (rad)'\nset key bottom left font ',13'\n",
      quote(study_name(dir) + ": work-precision (error versus cost)"));
  for (int panel = 0; panel < 2; ++panel) {
    b += panel == 0 ? "set xlabel 'wall time (s)'\n" : "set xlabel 'right-hand-side evaluations'\n";
    b += "plot ";
    for (size_t i = 0; i < lines.size(); ++i)
      b += fmt::format("{}'work_precision.dat' index {} using {}:3 with linespoints pt {} ps 1.5 "
                       "lc rgb '{}' title {} noenhanced",
                       i ? ", \\\n  " : "", i, panel == 0 ? 1 : 2, 5 + int(i % 4) * 2,
                       kColors[i % 8], quote(lines[i].first));
    b += "\n";
  }
  b += "unset multiplot\n";
  return {{"work_precision", b}};
}

}  // namespace sgfpt::experiment::plot
