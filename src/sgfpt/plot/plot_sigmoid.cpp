// `sgfpt plot --fixed-point SIGMOID.json` (paper Fig. 1) and `--fuzzy MODEL.json` (Fig. 6).
// The JSON objects are validated by the descriptor's own rules (load_descriptor_fragment).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sgfpt/fuzzy/fuzzy_approximator.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/enum_names.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/params_json.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot.hpp>
#include <sgfpt/sigmoid/fixed_point.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

std::string csv_number(double x) { return std::isfinite(x) ? number(x) : "NaN"; }

std::string formula(const SigmoidConfig& s) {
  if (const auto* p = s.kind == AtanhTanh::name ? s.params.get<AtanhTanhParams>() : nullptr)
    return fmt::format("F(x) = atanh(tanh(x + D)/2), D = {}", number(p->D));
  if (const auto* p = s.kind == TanhGenerated::name ? s.params.get<TanhGeneratedParams>() : nullptr)
    return fmt::format("F(x) = atanh(tanh(x) - K) + D, K = {}, D = {}", number(p->K), number(p->D));
  if (const auto* p = s.kind == Stretched::name ? s.params.get<StretchedParams>() : nullptr)
    return fmt::format("F(x) = B tanh(a (x + b)) + K, B = {}, a = {}, b = {}, K = {}",
                       number(p->B), number(p->a), number(p->b), number(p->K));
  if (const auto* p = s.kind == Generated::name ? s.params.get<GeneratedParams>() : nullptr)
    return fmt::format("F(x) = g⁻¹(g(x) - K) + D, g = {}, K = {}, D = {}",
                       kGeneratorNames[static_cast<std::size_t>(p->g)], number(p->K),
                       number(p->D));
  // A registered kind: its name and parameters as the resolved descriptor writes them.
  nlohmann::json j = nlohmann::json::object();
  io::detail::write_params(s.params, j);
  std::string text = "F(x) of sigmoid kind '" + s.kind + "'";
  for (const auto& [key, value] : j.items()) text += ", " + key + " = " + value.dump();
  return text;
}

// A descriptor object from a file or, when `arg` starts with '{', from the text itself (the
// command line's inline form), validated by the descriptor's rules either way.
ExperimentConfig fragment(const std::string& arg, std::string_view pointer, std::string_view what,
                          const std::string& option) {
  const size_t first = arg.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || arg[first] != '{')
    return load_descriptor_fragment(fs::path(arg), pointer, what);
  const std::string source = option + " (inline JSON)";
  return load_descriptor_fragment(parse_json_text(arg, source), fs::current_path(), pointer, source);
}

}  // namespace

std::vector<Figure> prepare_fixed_point(const std::string& sigmoid, const std::string& name,
                                        const std::string& option) {
  const SigmoidConfig s = fragment(sigmoid, "/controller/adaptation/sigmoid", "sigmoid", option)
                              .controller.adaptation.sigmoid;
  const Sigmoid F(s);
  double lo = 0.0, hi = 0.0;
  fixed_point_scan_range(s, lo, hi);
  const std::vector<FixedPoint> points = fixed_points(F, lo, hi);
  double a = 0.0, b = 0.0;  // the drawn x range: the fixed points with a margin around them
  if (!points.empty()) a = points.front().x, b = points.back().x;
  const double margin = std::max(1.0, 0.5 * (b - a));
  a = std::max(lo, a - margin);
  b = std::min(hi, b + margin);

  std::string data = "# x,F(x) (NaN where F is undefined)\n";
  constexpr int kSamples = 2000;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = a + (b - a) * i / kSamples;
    bool in_domain = true;
    const double y = F(x, in_domain);
    data += number(x) + "," + csv_number(in_domain ? y : std::nan("")) + "\n";
  }
  std::string fp = "# x*,F'(x*),contractive\n";
  for (const FixedPoint& p : points)
    fp += fmt::format("{},{},{}\n", number(p.x), number(p.slope), p.contractive() ? 1 : 0);

  // The drawn ranges (the data keep the wider sampled range): the fixed points with a small
  // margin, and in y what F and the identity reach there (F clipped where it runs off towards a
  // pole of its domain).
  double xa = a, xb = b;
  if (!points.empty()) {
    const double m = std::max(0.3, 0.3 * (points.back().x - points.front().x));
    xa = std::max(a, points.front().x - m);
    xb = std::min(b, points.back().x + m);
  }
  double ya = xa, yb = xb;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = a + (b - a) * i / kSamples;
    bool in_domain = true;
    const double y = F(x, in_domain);
    if (x < xa || x > xb || !in_domain || !std::isfinite(y)) continue;
    ya = std::min(ya, y);
    yb = std::max(yb, y);
  }
  ya = std::max(ya, xa - (xb - xa));
  yb = std::min(yb, xb + (xb - xa));
  const double pad = 0.03 * (yb - ya);

  std::string body = "set label 10 " + quote("Fixed points of " + formula(s) + " (" +
                                             s.kind + ")") +
                     " at screen 0.5, screen 0.955 center noenhanced font ',17'\n";
  body += "set xlabel 'x (dimensionless)'\nset ylabel 'F(x) (dimensionless)'\n"
          "set lmargin at screen 0.09\nset rmargin at screen 0.97\nset tmargin at screen 0.90\nset bmargin at screen 0.12\n"
          "set key inside bottom right Left reverse opaque box\n";
  body += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", number(xa), number(xb),
                      number(ya - pad), number(yb + pad));
  body += fmt::format("plot {0} using 1:2 with lines lw 2.5 lc rgb '{1}' title 'F(x)', \\\n"
                      "  {0} using 1:1 with lines dt 2 lc rgb '{2}' title 'identity y = x'",
                      quote(name + ".dat"), kColors[0], kColors[6]);
  for (size_t i = 0; i < points.size(); ++i) {
    const FixedPoint& p = points[i];
    const bool c = p.contractive();
    body += fmt::format(
        ", \\\n  {} every ::{}::{} using 1:1 with points pt {} ps 3 lc rgb '{}' title {}",
        quote(name + "_points.dat"), i, i, c ? 7 : 6, c ? kColors[1] : kColors[6],
        quote(fmt::format("{}: x* = {:.4f}, F' = {:.3f}", c ? "contractive" : "repelling",
                          p.x, p.slope)));
  }
  body += "\n";
  return {{name, body, {{name + ".dat", std::move(data)}, {name + "_points.dat", std::move(fp)}}}};
}

std::vector<Figure> prepare_fuzzy(const std::string& model, const std::string& name, const std::string& option) {
  if (fuzzy_io::fuzzy_format_of(model)) return prepare_fuzzy_file(model, name);  // a .fll/.fis
  const ModelConfig m = fragment(model, "/controller/model", "model", option).controller.model;
  const FuzzyApproximator mus(m.fuzzy_sin, [](double x) { return std::sin(x); });
  const FuzzyApproximator muc(m.fuzzy_cos, [](double x) { return std::cos(x); });
  const double a = std::min(m.fuzzy_sin.range[0], m.fuzzy_cos.range[0]);
  const double b = std::max(m.fuzzy_sin.range[1], m.fuzzy_cos.range[1]);

  std::string data = "# x,sin,mu_s,cos,mu_c\n";
  constexpr int kSamples = 1200;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = a + (b - a) * i / kSamples;
    data += fmt::format("{},{},{},{},{}\n", number(x), number(std::sin(x)), number(mus(x)),
                        number(std::cos(x)), number(muc(x)));
  }
  std::string nodes = "# rule nodes c_i,y_i: mu_s block, two blank lines, mu_c block\n";
  for (const FuzzyApproximator* f : {&mus, &muc}) {
    for (size_t i = 0; i < f->nodes().size(); ++i)
      nodes += number(f->nodes()[i]) + "," + number(f->consequents()[i]) + "\n";
    nodes += "\n\n";
  }

  auto describe = [](const FuzzyPartition& p) {
    return fmt::format("{} {} rules on [{:.3g}, {:.3g}]", p.rules, p.membership.kind,
                       p.range[0], p.range[1]);
  };
  const std::string rules = describe(m.fuzzy_sin) == describe(m.fuzzy_cos)
                                ? describe(m.fuzzy_sin)
                                : "μs " + describe(m.fuzzy_sin) + ", μc " + describe(m.fuzzy_cos);
  std::string body = "set label 10 " + quote("sin(x), μs(x), cos(x), μc(x): " + rules) +
                     " at screen 0.5, screen 0.955 center noenhanced font ',17'\n";
  body += "set xlabel 'x (rad)'\nset ylabel 'function value (dimensionless)'\n"
          "set key outside right top\nset rmargin at screen 0.74\nset tmargin at screen 0.90\n";
  body += fmt::format("set xrange [{}:{}]\nset yrange [-1.15:1.15]\n", number(a), number(b));
  const std::string d = quote(name + ".dat"), n = quote(name + "_nodes.dat");
  // Okabe–Ito: each function and its approximation in related hues told apart by shape too.
  body += fmt::format(
      "plot {0} using 1:2 with lines lw 3 lc rgb '{2}' title 'sin(x)', \\\n"
      "  {0} using 1:3 with lines lw 1.5 lc rgb '{3}' title 'μ_s(x)', \\\n"
      "  {1} index 0 using 1:2 with points pt 7 ps 1.2 lc rgb '{3}' title 'μ_s rule nodes', \\\n"
      "  {0} using 1:4 with lines lw 3 dt 2 lc rgb '{4}' title 'cos(x)', \\\n"
      "  {0} using 1:5 with lines lw 1.5 lc rgb '{5}' title 'μ_c(x)', \\\n"
      "  {1} index 1 using 1:2 with points pt 5 ps 1.2 lc rgb '{5}' title 'μ_c rule nodes'\n",
      d, n, kColors[6], kColors[0], kColors[2], kColors[1]);
  return {{name, body, {{name + ".dat", std::move(data)}, {name + "_nodes.dat", std::move(nodes)}}}};
}

}  // namespace sgfpt::plot
