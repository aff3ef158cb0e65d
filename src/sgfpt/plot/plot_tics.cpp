// Tick lists for log axes (see plot_tics.hpp).
#include <sgfpt/plot/plot_tics.hpp>

#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {

std::string log_tics(double lo, double hi) {
  const int k0 = int(std::floor(std::log10(lo) + 1e-9)), k1 = int(std::floor(std::log10(hi) + 1e-9));
  // The sparsest set that gives three ticks: the panels of a compare figure are ~300 px wide, and
  // seven m×10^k labels there overlap.
  const std::vector<std::vector<int>> choices = {{1}, {1, 3}, {1, 2, 5}, {1, 2, 3, 5, 7}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  std::vector<std::pair<double, int>> tics;  // value, exponent
  const int every = k1 - k0 > 8 ? 2 : 1;     // many decades: every second one
  for (const std::vector<int>& ms : choices) {
    tics.clear();
    for (int k = k0; k <= k1; ++k)
      for (int m : ms) {
        if (ms.size() == 1 && (k - k0) % every != 0) continue;
        const double v = k >= 0 ? m * std::pow(10.0, k) : m / std::pow(10.0, -k);  // 0.3, not 0.30000000000000004
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) tics.push_back({v, k});
      }
    if (tics.size() >= 3) break;
  }
  bool plain = true;
  for (const auto& [v, k] : tics) plain = plain && v >= 1e-3 * (1 - 1e-9) && v < 1e4;
  std::string s = "(";
  for (size_t i = 0; i < tics.size(); ++i) {
    const auto [v, k] = tics[i];
    const long m = std::lround(k >= 0 ? v / std::pow(10.0, k) : v * std::pow(10.0, -k));
    const std::string label = plain    ? fmt::format("{:g}", v)
                              : m == 1 ? fmt::format("10^{{{}}}", k)
                                       : fmt::format("{}×10^{{{}}}", m, k);
    s += fmt::format("{}{} {}", i ? ", " : "", quote(label), number(v));
  }
  return s + ")";
}

}  // namespace sgfpt::plot
