// The run figures every law has (tracking, tracking error, accelerations) and fpt's tuning
// figure, for n joints; for the pendulum under fpt the scripts are those of the paper's figures.
#include <sgfpt/plot/plot_run.hpp>

#include <fmt/format.h>

#include <sgfpt/plot/plot_run_parts.hpp>

namespace sgfpt::plot {
using namespace parts;

namespace parts {

std::string time_range(const RunPlot& r) {
  if (!r.span || !(r.span->second > r.span->first)) return "";
  return fmt::format("set xrange [{}:{}]\n", number(r.span->first), number(r.span->second));
}

std::string panels(const RunPlot& r, const std::string& what, int rows) {
  // The legends' left edges at one screen x, whatever their widths (an "outside" key is centred
  // in the margin, so that keys of different widths did not line up).
  return fmt::format(
      "set multiplot layout {},1 title {} noenhanced font ',17'\n"
      "set lmargin at screen 0.12\n"
      "set rmargin at screen 0.76\n"
      "set key at screen 0.78, graph 1 left top Left reverse\n{}",
      rows, quote(r.title_prefix + r.label + ": " + what), time_range(r));
}

std::string curve(const std::string& data, const std::string& using_spec, const char* color,
                  const std::string& title, const std::string& style) {
  return fmt::format("{} using {} with lines {} lc rgb '{}' title {}", data, using_spec, style,
                     color, quote(title));
}

std::string metrics_marker(const RunPlot& r) {
  if (r.metrics_from <= 0.0) return "";
  return fmt::format(
      "set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead dt 3 lw 1.5 lc rgb '{1}'\n"
      "set label 1 'metrics from t = {0} s' at {0}, graph 0.95 offset 0.5,0 left "
      "tc rgb '{1}'\n",
      number(r.metrics_from), kInk);
}

const char* colour(int j) { return kColors[(j - 1) % 7]; }

std::string x_axis(int row, int rows) {
  if (row + 1 < rows) return row == 0 ? "set format x ''\n" : "";
  return "set format x '% g'\nset xlabel 't (s)'\n";
}

std::string error_of(int j) { return fmt::format("(column('q{0}_nom')-column('q{0}'))", j); }

std::string error_unit() {
  // The largest unit that keeps the numbers below 1000 (never tick labels like "0.0004").
  return "ek = emax > 0 ? floor(log10(emax)/3.0) : 0\n"
         "ek = ek < -4 ? -4 : (ek > 0 ? 0 : ek)\n"
         "escale = 10.0**(-3*ek); eunit = word('prad nrad µrad mrad rad', 5 + ek)\n";
}

std::string error_stats(const RunPlot& r) {
  std::string b = "emax = 0; emin = 1e300\n";
  for (int j = 1; j <= r.joints; ++j)
    b += fmt::format(
        "stats [*:*][*:*] {} using (v = abs{}, emax = (v > emax ? v : emax), "
        "emin = (v > 0 && v < emin ? v : emin), 0) nooutput\n",
        quote(r.data), error_of(j));
  b += error_unit();
  b += // No log of zero: the smallest positive |e|, at least 1e-12, to its decade.
       "elo = emin < 1e300 ? (emin > 1e-12 ? emin : 1e-12) : 1e-12\n"
       "elo = 10.0**floor(log10(elo))\n"
       "ehi = emax > elo ? 10.0**ceil(log10(emax)) : 10*elo\n"
       "if (ehi <= elo) { ehi = 10*elo }\n"
       // At most about five labelled decades, so that the labels of a short panel do not touch.
       "estep = 10.0**ceil(log10(ehi/elo)/5.0)\n";
  return b;
}

std::string log_error_panel(const RunPlot& r) {
  std::string b = "set format x '% g'\nset xlabel 't (s)'\nset ylabel '|e_j| (rad)'\n"
                  "set logscale y\nset yrange [elo:ehi]\nset ytics elo, estep\nset format y '10^{%L}'\n";
  b += metrics_marker(r);
  b += "plot ";
  for (int j = 1; j <= r.joints; ++j)
    b += (j == 1 ? "" : ", \\\n  ") + curve(j == 1 ? quote(r.data) : "''", "'t':(abs" + error_of(j) + ")",
                                           colour(j), fmt::format("|e_{}|", j));
  return b + "\n";
}

}  // namespace parts

namespace {

// "'series.csv' using ... , \\\n  '' using ..." for joints 1..n.
template <class Curve>
std::string per_joint(const RunPlot& r, Curve one) {
  std::string s;
  for (int j = 1; j <= r.joints; ++j) s += (j == 1 ? "" : ", \\\n  ") + one(j, j == 1 ? quote(r.data) : "''");
  return s + "\n";
}

}  // namespace

Figure tracking_figure(const RunPlot& r, const std::string& name) {
  // The paper's pendulum keeps its colours; with more joints a nominal curve has its joint's.
  const char* nominal[] = {kColors[5], kColors[4]};
  std::string b = panels(r, "trajectory tracking", 3);
  if (r.joints > 3) b += "set key font ',11' spacing 1 maxcols 1\n";  // 2n entries in one column
  b += error_stats(r);
  b += "set ylabel 'q_j (rad)'\nset format x ''\n";
  std::string top;
  for (int j = 1; j <= r.joints; ++j)
    top += (j == 1 ? "" : ", \\\n  ") +
           curve(j == 1 ? quote(r.data) : "''", fmt::format("'t':'q{}_nom'", j),
                 r.joints <= 2 ? nominal[j - 1] : colour(j), fmt::format("q_{}^N nominal", j),
                 "lw 3.5 dt 2") +
           ", \\\n  " + curve("''", fmt::format("'t':'q{}'", j), colour(j), fmt::format("q_{} realized", j));
  b += "plot " + top + "\n";
  b += "set ylabel sprintf('e_j = q_j^N - q_j (%s)', eunit)\nset format y '% g'\n";
  b += "plot " + per_joint(r, [](int j, const std::string& d) {
         return curve(d, "'t':(escale*" + error_of(j) + ")", colour(j), fmt::format("e_{}", j));
       });
  b += log_error_panel(r);
  b += "unset multiplot\n";
  return {name, b};
}

Figure tracking_error_figure(const RunPlot& r, const std::string& name) {
  std::string b = title_line(r.title_prefix + r.label + ": tracking error |q^N - q| (log scale)");
  b += time_range(r) + error_stats(r);
  b += "set logscale y\nset yrange [elo:ehi]\nset ytics elo, estep\nset format y '10^{%L}'\nset xlabel 't (s)'\n"
       "set ylabel '|e_j| = |q_j^N - q_j| (rad)'\nset key top right\n";
  b += metrics_marker(r);
  b += "plot " + per_joint(r, [](int j, const std::string& d) {
         return curve(d, "'t':(abs" + error_of(j) + ")", colour(j), fmt::format("|e_{}|", j));
       });
  return {name, b};
}

Figure accelerations_figure(const RunPlot& r, const std::string& name) {
  const bool fpt = r.law == "fpt";
  const std::string what = fpt ? "accelerations: desired, deformed, realized"
                               : "accelerations: reference, realized";
  // Up to 3 joints a column of panels with the legends beside them; more in two columns with
  // the legends inside, in smaller type.
  const bool grid = r.joints > 3;
  std::string b;
  if (!grid) {
    b = panels(r, what, r.joints);
  } else {
    b = fmt::format(
        "set multiplot layout {},2 title {} noenhanced font ',17'\n"
        "set key inside top right font ',10' samplen 2 spacing 1\n"
        "set tics font ',10'\nset xlabel font ',12'\nset ylabel font ',12'\n{}",
        (r.joints + 1) / 2, quote(r.title_prefix + r.label + ": " + what), time_range(r));
  }
  for (int j = 1; j <= r.joints; ++j) {
    if (!grid) b += x_axis(j - 1, r.joints);
    else if (j == 1) b += "set format x ''\n";
    else if (j == r.joints - 1 || j == r.joints) b += "set format x '% g'\nset xlabel 't (s)'\n";
    b += fmt::format("set ylabel 'joint {} (rad/s^2)'\n", j);
    const std::string d = quote(r.data);
    if (fpt)
      b += "plot " +
           curve(d, fmt::format("'t':'ddq{}_des'", j), kColors[6], fmt::format("ddq_{}^{{Des}}", j),
                 "lw 3") + ", \\\n  " +
           curve("''", fmt::format("'t':'ddq{}_def'", j), kColors[0],
                 fmt::format("ddq_{}^{{Def}} (r)", j), "lw 1.5") + ", \\\n  " +
           curve("''", fmt::format("'t':'ddq{}_real'", j), kColors[1],
                 fmt::format("ddq_{}^{{Real}} (f)", j), "lw 1 dt 2") + "\n";
    else
      b += "plot " +
           curve(d, fmt::format("'t':'ddq{}_ref'", j), kColors[6], fmt::format("ddq_{}^{{ref}}", j),
                 "lw 3") + ", \\\n  " +
           curve("''", fmt::format("'t':'ddq{}_real'", j), kColors[1],
                 fmt::format("ddq_{}^{{Real}}", j), "lw 1 dt 2") + "\n";
  }
  b += "unset multiplot\n";
  return {name, b};
}

bool draws_tuning(const RunPlot& r) {
  return r.law == "fpt" && r.adaptation == "sgfpt" && r.tuner == "forgetting_buffer";
}

Figure tuning_figure(const RunPlot& r, const std::string& name) {
  const std::string d = quote(r.data);
  const int n = r.joints;
  std::string b = panels(r, "tuned parameters and forgetting buffer");
  // α starts at its largest value: a margin above it, so that its curve is not the border.
  b += "amax = 0\n";
  for (int j = 1; j <= n; ++j)
    b += fmt::format("stats [*:*][*:*] {} using 'alpha{}' name 'A{}' nooutput\namax = A{}_max > amax ? A{}_max : amax\n",
                     d, j, j, j, j);
  b += "set format x ''\nset ylabel 'α_j (dimensionless)'\n"
       "set yrange [0:(amax > 0 ? 1.08*amax : 1)]\n";
  b += "plot " + per_joint(r, [](int j, const std::string& data) {
         return curve(data, fmt::format("'t':'alpha{}'", j), colour(j), fmt::format("α_{}", j));
       });
  // The buffer's start-up transient is orders of magnitude larger than its later content: the
  // y range is that of t >= 10 % of the run, so that the negative excursions stay visible.
  // (stats filters by the current ranges: [*:*][*:*] lifts those the panels set.)
  b += fmt::format("stats [*:*][*:*] {} using 't' name 'T' nooutput\n", d);
  for (int j = 1; j <= n; ++j)
    b += fmt::format(
        "stats [*:*][*:*] {0} using (column('t') >= T_min + 0.1*(T_max - T_min) ? column('buffer{1}') : NaN) "
        "name 'B{1}' nooutput\n", d, j);
  if (n == 1) b += "lo = B1_min; hi = B1_max\n";
  else b += "lo = B1_min < B2_min ? B1_min : B2_min; hi = B1_max > B2_max ? B1_max : B2_max\n";
  for (int j = 3; j <= n; ++j)
    b += fmt::format("lo = lo < B{0}_min ? lo : B{0}_min; hi = hi > B{0}_max ? hi : B{0}_max\n", j);
  // The values in a power of ten of their unit, named in the axis label: ticks read 0, 1, 2.
  b += "bm = abs(lo) > abs(hi) ? abs(lo) : abs(hi)\n"
       "bk = bm > 0 ? floor(log10(bm)) : 0\nbscale = 10.0**(-bk)\n"
       "set ylabel (bk == 0 ? 'b_j ((rad/s^2)^2)' : sprintf('b_j (10^{%d} (rad/s^2)^2)', bk))\n"
       "set style textbox opaque noborder\n"
       "set label 3 'forgetting buffer b_j ← β b_j + d_{k,j} d_{k-1,j},  d_k = r_k - r_{k-1}' "
       "at graph 0.01, graph 0.9 left front boxed font ',13'\n"
       "if (hi > lo) { pad = 0.08*(hi - lo); set yrange [bscale*(lo - pad):bscale*(hi + pad)]; "
       "set label 2 'start-up transient clipped' at graph 0.99, graph 0.9 right front boxed "
       "font ',13' tc rgb '" + std::string(kInk) + "' } else { set yrange [bscale*lo - 1:bscale*hi + 1] }\n"
       "set format x '% g'\nset xlabel 't (s)'\nset format y '% g'\n";
  b += "plot " + per_joint(r, [n](int j, const std::string& data) {
         return curve(data, fmt::format("'t':(bscale*column('buffer{}'))", j), colour(j + n),
                      fmt::format("b_{}", j));
       });
  b += "unset multiplot\n";
  return {name, b};
}

}  // namespace sgfpt::plot
