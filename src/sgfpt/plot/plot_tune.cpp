// The convergence figure of a tune (docs/tuning.md, "The convergence figure"): the objective and
// the best so far against the evaluation, and each parameter's way through its scaled range.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/plot/plot_studies.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::plot {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A parameter of tune.json as the figure needs it: its range and scale (the rest is the tune's).
tune::Parameter parameter_of(const nlohmann::json& doc, const std::string& pointer, const fs::path& file) {
  const auto bad = [&](const std::string& what) {
    return PlotInputError(fmt::format("{}: /parameters/{}: {}", file.string(), figure_text(pointer), what));
  };
  if (!doc.is_object() || !doc.contains("parameters") || !doc["parameters"].is_object() ||
      !doc["parameters"].contains(pointer))
    throw bad("missing (history.csv has a column for it)");
  const nlohmann::json& p = doc["parameters"][pointer];
  tune::Parameter out;
  out.pointer = pointer;
  if (!p.is_object() || !p.contains("low") || !p.contains("high") || !p["low"].is_number() || !p["high"].is_number())
    throw bad("expected an object with the numbers low and high");
  out.low = p["low"].get<double>(), out.high = p["high"].get<double>();
  if (p.contains("scale") && p["scale"] == "log") out.scale = tune::Scale::log;
  if (!(out.low < out.high) || !std::isfinite(out.high - out.low) || (out.scale == tune::Scale::log && !(out.low > 0)))
    throw bad("not a range a tune takes");
  return out;
}

}  // namespace

bool is_tune_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "history.csv", ec) && fs::is_regular_file(dir / "tune.json", ec);
}

std::vector<Figure> tune_figures(const fs::path& dir) {
  const nlohmann::json doc = read_json(dir / "tune.json");
  const Table t = read_table(dir / "history.csv");
  const std::size_t evaluation = t.require("evaluation"), objective = t.require("objective"),
                    feasible = t.require("feasible");
  // The parameters: history.csv's columns between `evaluation` and `objective` (docs/tuning.md).
  std::vector<tune::Parameter> params;
  std::vector<std::size_t> columns;
  for (std::size_t c = evaluation + 1; c < objective; ++c) {
    params.push_back(parameter_of(doc, t.header[c], dir / "tune.json"));
    columns.push_back(c);
  }
  if (params.empty()) throw PlotInputError(fmt::format("{}: no parameter columns", t.file));
  if (t.rows.empty()) throw NothingToDraw(fmt::format("{}: no evaluation yet", t.file));

  // convergence.dat: evaluation, objective (NaN when infeasible), best so far, infeasible (1 or
  // NaN), then u per parameter.
  std::string data = "# evaluation,objective (feasible only),best so far,infeasible,";
  for (std::size_t k = 0; k < params.size(); ++k) data += fmt::format("{}u({})", k ? "," : "", dat_field(params[k].pointer));
  data += "\n";
  double best = kNaN, low = kNaN, high = kNaN;
  long best_at = 0, n = 0, infeasible = 0;
  bool positive = true;
  for (const auto& row : t.rows) {
    io::throw_if_interrupted(kDrawing);
    const auto e = to_number(row[evaluation]);
    if (!e) throw PlotInputError(fmt::format("{}: an evaluation number '{}'", t.file, figure_text(row[evaluation])));
    const auto f = to_number(row[objective]);
    const bool ok = row[feasible] == "true" && f;
    if (ok) {
      if (!(*f >= best)) best = *f, best_at = static_cast<long>(*e);  // the first of equal ones, as best.json
      low = std::isnan(low) ? *f : std::min(low, *f), high = std::isnan(high) ? *f : std::max(high, *f);
      positive = positive && *f > 0;
    } else {
      ++infeasible;
    }
    data += fmt::format("{},{},{},{}", number(*e), ok ? number(*f) : "NaN", std::isnan(best) ? "NaN" : number(best),
                        ok ? "NaN" : "1");
    for (std::size_t k = 0; k < params.size(); ++k) {
      const auto x = to_number(row[columns[k]]);
      data += ',';
      data += x ? number(tune::to_scaled(params[k], *x)) : std::string("NaN");
    }
    data += "\n";
    n = std::max(n, static_cast<long>(*e));
  }
  // best.json's at_bound, when the tune ended (an interrupted one has none yet).
  std::vector<std::string> at_bound;
  std::error_code ec;
  if (fs::is_regular_file(dir / "best.json", ec)) {
    const nlohmann::json b = read_json(dir / "best.json");
    if (b.is_object() && b.contains("at_bound") && b["at_bound"].is_array())
      for (const auto& p : b["at_bound"])
        if (p.is_string()) at_bound.push_back(p.get<std::string>());
  }
  const std::string name = doc.is_object() && doc.contains("name") && doc["name"].is_string()
                               ? doc["name"].get<std::string>()
                               : fs::absolute(dir).lexically_normal().filename().string();

  // One column of panels on one x range: the objective's (taller) above one per parameter.
  const std::size_t p = params.size();
  const int height = static_cast<int>(std::min<std::size_t>(20000, 200 + 420 + 230 * p));
  const double top = 1.0 - 80.0 / height, bottom = 70.0 / height;
  const double obj_h = (top - bottom) * 420.0 / (420.0 + 230.0 * double(p));
  std::string b = terminal(1200, height, "Sans,13", 1.5);
  b += fmt::format("set multiplot title {} noenhanced font ',16'\n", quote(name + ": convergence"));
  b += fmt::format("set xrange [0.5:{}]\nset lmargin at screen 0.10\nset rmargin at screen 0.78\n", number(double(n) + 0.5));
  b += "set key at screen 0.79, graph 1 left top Left reverse font ',11' samplen 2\nset format x ''\n";
  if (!std::isnan(best))
    b += fmt::format("set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead dt 3 lw 1.2 lc rgb '{1}'\n", best_at, kColors[6]);
  // The objective: every feasible evaluation, the best so far, and the infeasible ones as ticks
  // along the top (on y2 in [0, 1], so they show whatever the objective's range).
  const double split = top - obj_h;
  b += fmt::format("set tmargin at screen {}\nset bmargin at screen {}\n", number(top), number(split + 0.02));
  if (std::isnan(best))  // nothing feasible: gnuplot cannot autoscale no points
    b += "set yrange [0:1]\nset label 2 'no feasible evaluation' at graph 0.5, graph 0.5 center font ',16'\n";
  else if (positive && high > low)
    b += "set logscale y\nset format y '10^{%L}'\n";
  b += "set ylabel 'objective'\nset y2range [0:1]\nunset y2tics\nplot ";
  b += fmt::format("'convergence.dat' using 1:2 with points pt 7 ps 0.8 lc rgb '{}' title 'evaluation', \\\n"
                   "  'convergence.dat' using 1:3 with steps lw 2 lc rgb '{}' title 'best so far'",
                   kColors[0], kColors[1]);
  if (infeasible) b += fmt::format(", \\\n  'convergence.dat' using 1:($4*0.96) axes x1y2 with points pt 2 ps 0.9 lc rgb '{}' "
                                   "title {}", kColors[3], quote(fmt::format("infeasible ({})", infeasible)));
  if (!std::isnan(best)) b += fmt::format(", \\\n  NaN with lines dt 3 lw 1.2 lc rgb '{}' title {}", kColors[6],
                                          quote(fmt::format("best: evaluation {}", best_at)));
  b += "\nunset logscale y\nunset label 2\nset format y '%g'\nunset ylabel\n";
  // A panel per parameter in the optimizer's coordinates, the interior rule's band dashed.
  const double each = (split - bottom) / double(p);
  b += "set yrange [-0.05:1.05]\nset ytics 0, 0.25, 1\nset key font ',10'\n";
  for (std::size_t k = 0; k < p; ++k) {
    const double hi = split - double(k) * each, lo = hi - each;
    const bool edge = std::find(at_bound.begin(), at_bound.end(), params[k].pointer) != at_bound.end();
    b += fmt::format("set tmargin at screen {}\nset bmargin at screen {}\n", number(hi - 0.012), number(lo + 0.012));
    if (k + 1 == p) b += "set format x '%g'\nset xlabel 'evaluation'\n";
    b += fmt::format("set ylabel {} noenhanced font ',10'\n", quote("u: " + params[k].pointer));
    b += fmt::format("plot 'convergence.dat' using 1:{} with linespoints pt 7 ps 0.6 lc rgb '{}' title {}, \\\n"
                     "  0.01 with lines dt 2 lc rgb '{}' {}, 0.99 with lines dt 2 lc rgb '{}' notitle\n",
                     5 + k, edge ? kColors[1] : kColors[2],
                     quote(fmt::format("[{}, {}]{}{}", number(params[k].low), number(params[k].high),
                                       params[k].scale == tune::Scale::log ? " log" : "", edge ? ", at its bound" : "")),
                     kColors[6], k == 0 ? "title '1 % of the range'" : "notitle", kColors[6]);
  }
  b += "unset multiplot\n";
  return {{"convergence", b, {{"convergence.dat", std::move(data)}}}};
}

}  // namespace sgfpt::plot
