// The heat map of a two-parameter grid block, its parameter names and its colour bar (see
// plot_suite_parts.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot_suite_parts.hpp>
#include <sgfpt/plot/plot_tics.hpp>

namespace sgfpt::plot::suite_parts {
namespace fs = std::filesystem;

namespace {

// The docs' symbols (descriptor.md, model.md) of the parameters a sweep usually varies.
const std::map<std::string, std::string>& symbols() {
  static const std::map<std::string, std::string> s = {
      {"/kinematics/lambda", "Λ"},
      {"/controller/period", "T (s)"},
      {"/controller/adaptation/A", "A"},
      {"/controller/adaptation/B", "B"},
      {"/controller/adaptation/K", "K"},
      {"/controller/adaptation/threshold", "ε"},
      {"/controller/adaptation/sigmoid/D", "D"},
      {"/controller/adaptation/sigmoid/K", "K"},
      {"/controller/adaptation/tuner/beta", "β"},
      {"/controller/adaptation/tuner/decrease", "c_dec"},
      {"/controller/adaptation/tuner/increase", "c_inc"},
      {"/controller/adaptation/tuner/alpha_min", "α_min"},
      {"/controller/model/m", "m̂ (kg)"},
      {"/controller/model/L", "L̂ (m)"},
      {"/controller/model/g", "ĝ (m/s²)"},
      {"/controller/sensor/delay", "d (cycles)"},
      {"/integrator/step", "h (s)"},
  };
  return s;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// 1, 2 or 5 times a power of ten, the smallest at least x.
double nice_step(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= x * (1 - 1e-9)) return m * p;
  return 10 * p;
}

}  // namespace

std::string parameter_label(const std::string& pointer) {
  std::vector<std::string> parts;  // the pointer's components, ~1 and ~0 unescaped
  for (size_t i = 1; i <= pointer.size();) {
    const size_t j = std::min(pointer.find('/', i), pointer.size());
    std::string c;
    for (size_t k = i; k < j; ++k) {
      if (pointer[k] == '~' && k + 1 < j) c += pointer[++k] == '1' ? '/' : '~';
      else c += pointer[k];
    }
    parts.push_back(c);
    i = j + 1;
  }
  // The last two components, an array index joined to its array: "noise.q[0]".
  std::string tail;
  int named = 0;
  for (size_t k = parts.size(); k-- > 0 && named < 2;) {
    if (all_digits(parts[k]) && k > 0) {
      tail = "[" + parts[k] + "]" + tail;
      continue;
    }
    tail = parts[k] + (tail.empty() || tail[0] == '[' ? "" : ".") + tail;
    ++named;
  }
  std::replace(tail.begin(), tail.end(), '/', '|');  // an escaped '/' in a key: no '/' on the axis
  const auto it = symbols().find(pointer);
  return it == symbols().end() ? tail : it->second + " (" + tail + ")";
}

std::string colour_bar(double lo, double hi) {
  std::vector<std::pair<double, std::string>> tics;
  std::string b;
  if (hi / lo >= 10.0) {
    // Whole decades, so that the bar starts and ends on a labelled tick.
    const double a = std::pow(10.0, std::floor(std::log10(lo) + 1e-9)), z = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    return fmt::format("set logscale cb\nset cbrange [{}:{}]\nset cbtics {}\nset mcbtics default\n", number(a),
                       number(z), log_tics(a, z));
  } else {
    if (hi <= lo) lo *= 0.9, hi *= 1.1;  // one value: a bar around it
    const double step = nice_step((hi - lo) / 4);
    const double a = std::floor(lo / step + 1e-9) * step, z = std::ceil(hi / step - 1e-9) * step;
    for (double v = a; v <= z + step * 1e-6; v += step) tics.push_back({v, fmt::format("{:.3g}", v)});
    b += fmt::format("unset logscale cb\nset cbrange [{}:{}]\n", number(a), number(z));
  }
  b += "set cbtics (";
  for (size_t i = 0; i < tics.size(); ++i) b += fmt::format("{}{} {}", i ? ", " : "", quote(tics[i].second), number(tics[i].first));
  return b + ")\nset mcbtics default\n";
}

Figure heatmap(const Table& t, const Block& block, const std::string& suite) {
  const std::string name = block.name + "_heatmap";
  const size_t cx = t.require(block.parameters[0]), cy = t.require(block.parameters[1]);
  const std::vector<std::string> xs = distinct(t, cx, block.rows), ys = distinct(t, cy, block.rows);
  std::vector<size_t> maxima;  // max_abs_error_1..n
  for (const Metric& m : metrics_of(t))
    if (m.column.starts_with("max_abs_error_")) maxima.push_back(t.require(m.column));
  std::map<std::pair<size_t, size_t>, std::pair<std::string, std::string>> cells;
  double lo = INFINITY, hi = 0;
  for (size_t r : block.rows) {
    io::throw_if_interrupted(kDrawing);
    const auto& row = t.rows[r];
    const size_t ix = size_t(std::find(xs.begin(), xs.end(), row[cx]) - xs.begin());
    const size_t iy = size_t(std::find(ys.begin(), ys.end(), row[cy]) - ys.begin());
    std::optional<double> e;
    if (ok(t, row))
      for (size_t c : maxima) {
        const auto x = to_number(row[c]);
        if (!x) {
          e.reset();
          break;
        }
        e = std::max(e.value_or(*x), *x);
      }
    if (e && *e <= 0) e.reset();  // not on the log colour scale
    if (e) lo = std::min(lo, *e), hi = std::max(hi, *e);
    const auto status = t.column("status");
    cells[{ix, iy}] = {e ? number(*e) : "NaN", e ? fmt::format("{:.1e}", *e) : status ? dat_field(row[*status]) : "no value"};
  }
  std::string data = fmt::format("# ix,iy,max over joints 1..{} of max_abs_error,label; x {}, y {}\n",
                                 maxima.size(), figure_text(block.parameters[0]), figure_text(block.parameters[1]));
  for (size_t ix = 0; ix < xs.size(); ++ix) {
    for (size_t iy = 0; iy < ys.size(); ++iy) {
      const auto it = cells.find({ix, iy});
      data += fmt::format("{},{},{},{}\n", ix, iy, it == cells.end() ? "NaN" : it->second.first,
                          it == cells.end() ? "missing" : it->second.second);
    }
    data += "\n";
  }
  // Every value as a tick, or about ten of them on a large grid.
  auto tics = [](const std::vector<std::string>& vals) {
    const size_t every = std::max<size_t>(1, (vals.size() + 9) / 10);
    std::string s = "(";
    for (size_t i = 0; i < vals.size(); i += every) s += fmt::format("{}{} {}", i ? ", " : "", quote(vals[i]), i);
    return s + ")";
  };
  std::string b = title_line(fmt::format("{}, block {}: max tracking error (max over t{}), {} of {} runs ok", suite,
                                         block.name, maxima.size() > 1 ? " and the joints" : "", block.ok,
                                         block.rows.size()));
  b += "set xlabel " + quote(parameter_label(block.parameters[0])) + " noenhanced\nset ylabel " +
       quote(parameter_label(block.parameters[1])) + " noenhanced\n";
  b += "set xtics " + tics(xs) + " noenhanced\nset ytics " + tics(ys) + " noenhanced\nunset grid\nunset key\n";
  b += fmt::format("set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n", number(double(xs.size()) - 0.5),
                   number(double(ys.size()) - 0.5));
  b += hi > 0 ? colour_bar(lo, hi) : "set cbrange [0:1]\n";
  // viridis (colour-blind safe, monotone in lightness); cells without a value stay blank.
  b += "set cblabel 'max tracking error (rad)'\nset colorbox vertical user origin screen 0.86,0.15 size "
       "screen 0.03,0.7\nset rmargin at screen 0.82\n"
       "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
       "set style textbox opaque margins 2,2 noborder\n";
  b += "plot " + quote(name + ".dat") + " using 1:2:3 with image";
  if (xs.size() * ys.size() <= 100)
    b += fmt::format(", \\\n  '' using 1:2:4 with labels boxed font ',13' tc rgb '{}'", kColors[6]);
  b += "\n";
  return {name, b, {{name + ".dat", std::move(data)}}};
}

}  // namespace sgfpt::plot::suite_parts
