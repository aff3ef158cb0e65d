#include <sgfpt/sigmoid/fixed_point.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace sgfpt {
namespace {

// Scan spacing: fine enough to separate the paper's fixed points, bounded in cost.
constexpr double kScanStep = 1e-3;
constexpr long kMinScanPoints = 1000, kMaxScanPoints = 40000;

// Residual F(x) − x, or NaN outside F's domain.
double residual(const Sigmoid& F, double x) {
  bool ok = true;
  const double y = F(x, ok);
  return ok ? y - x : std::nan("");
}

// Bisection on a bracket [a, b] with a sign change, to the limit of doubles: the result is the
// root's neighbouring double with the smaller residual, whatever the bracket. (Closed loops
// with the forgetting-buffer tuner are sensitive to the last bit of x*.)
double bisect(const Sigmoid& F, double a, double b, double ra) {
  for (int i = 0; i < 2200; ++i) {
    const double m = a + (b - a) / 2.0;
    if (m <= a || m >= b) break;
    const double rm = residual(F, m);
    if (rm == 0.0) return m;
    if ((rm < 0.0) == (ra < 0.0)) { a = m; ra = rm; } else { b = m; }
  }
  const double rb = residual(F, b);
  return std::fabs(ra) <= std::fabs(rb) ? a : b;
}

}  // namespace

void fixed_point_scan_range(const SigmoidConfig& c, double& lo, double& hi) {
  const std::array<double, 2> r = Sigmoid(c).scan_range();
  lo = r[0];
  hi = r[1];
}

std::vector<FixedPoint> fixed_points(const Sigmoid& F, double lo, double hi) {
  std::vector<FixedPoint> out;
  // Clamped as a double first: a huge sigmoid parameter makes the span infinite (issue 8).
  const double span = (hi - lo) / kScanStep;
  const long n = span < static_cast<double>(kMaxScanPoints)
                     ? std::max(static_cast<long>(span), kMinScanPoints) : kMaxScanPoints;
  const double dx = (hi - lo) / static_cast<double>(n);
  double x0 = lo, r0 = residual(F, lo);
  for (long i = 1; i <= n; ++i) {
    const double x1 = lo + dx * static_cast<double>(i), r1 = residual(F, x1);
    if (std::isfinite(r0) && std::isfinite(r1)) {
      double x = std::nan("");
      if (r0 == 0.0) x = x0;
      else if ((r0 < 0.0) != (r1 < 0.0) && r1 != 0.0) x = bisect(F, x0, x1, r0);
      if (!std::isnan(x)) out.push_back({x, F.derivative(x)});
    }
    x0 = x1; r0 = r1;
  }
  if (std::isfinite(r0) && r0 == 0.0) out.push_back({x0, F.derivative(x0)});
  return out;
}

std::optional<FixedPoint> contractive_fixed_point(const Sigmoid& F) {
  const std::array<double, 2> range = F.scan_range();
  std::optional<FixedPoint> best;
  for (const FixedPoint& p : fixed_points(F, range[0], range[1]))
    if (p.contractive() && (!best || std::fabs(p.x) < std::fabs(best->x))) best = p;
  return best;
}

}  // namespace sgfpt
