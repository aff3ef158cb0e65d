// The statistics core (docs/statistics.md): quantiles, summaries, the bootstrap interval of the
// median and the Wilcoxon signed-rank test. Pure functions of their inputs; no I/O, no threads.
#include <sgfpt/stats/stats.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/special_functions/beta.hpp>

#include <sgfpt/stats/counter_rng.hpp>

namespace sgfpt::stats {

namespace {

void require_finite(std::span<const double> v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + ": values must be finite");
}

// a + t (b − a): exactly a at t = 0 and whenever a = b (docs/statistics.md §1).
double lerp(double a, double b, double t) { return a + t * (b - a); }

// The type-7 median of v, reordering v: the same value quantile_sorted(sort(v), 0.5) gives, by
// selection instead of a full sort.
double median_in_place(std::vector<double>& v) {
  const std::size_t n = v.size();
  const double h = static_cast<double>(n - 1) * 0.5;
  const auto k = static_cast<std::size_t>(h);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  const double lo = v[k];
  if (k + 1 == n || h == static_cast<double>(k)) return lo;
  const double hi = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(k) + 1, v.end());
  return lerp(lo, hi, h - static_cast<double>(k));
}

// An index in [0, n) from 64 random bits: floor(bits · n / 2⁶⁴), the high word of the 128-bit
// product (Lemire's multiply-shift); the bias is below n / 2⁶⁴ (docs/statistics.md §3).
std::size_t index_below(std::uint64_t bits, std::size_t n) {
  __extension__ using u128 = unsigned __int128;
  return static_cast<std::size_t>((static_cast<u128>(bits) * static_cast<u128>(n)) >> 64);
}

// The type-7 median of n draws of the sample `values` counted in `drawn` (drawn[i]: how often
// values[i] was drawn; they sum to n), `order` listing the indices by ascending value: the value
// median_in_place gives for the draws themselves, as both take the same order statistics k and
// k + 1.
double median_of_counts(std::span<const std::uint32_t> drawn, std::span<const std::uint32_t> order,
                        std::span<const double> values) {
  const std::size_t n = values.size();
  const double h = static_cast<double>(n - 1) * 0.5;
  const auto k = static_cast<std::size_t>(h);
  std::size_t pos = 0, below = drawn[order[0]];  // draws of the values at order[0 … pos]
  while (below <= k) below += drawn[order[++pos]];
  const double lo = values[order[pos]];
  if (k + 1 == n || h == static_cast<double>(k)) return lo;
  if (below == k + 1)  // order statistic k + 1 is the next value drawn
    do ++pos;
    while (drawn[order[pos]] == 0);
  return lerp(lo, values[order[pos]], h - static_cast<double>(k));
}

// Counting the draws per value gives selection's bytes when every value equal to another
// has its bits (only -0.0 and 0.0 are equal and differ: which one selection returns depends on
// where it moved them) and the indices fit 32 bits.
bool counting_applies(std::span<const double> values) {
  if (values.size() > std::numeric_limits<std::uint32_t>::max()) return false;
  bool negative_zero = false, positive_zero = false;
  for (double x : values)
    if (x == 0.0) (std::signbit(x) ? negative_zero : positive_zero) = true;
  return !(negative_zero && positive_zero);
}

}  // namespace

double quantile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile_sorted: empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile_sorted: p must be in [0, 1]");
  const std::size_t n = sorted.size();
  const double h = static_cast<double>(n - 1) * p;
  const auto k = std::min(static_cast<std::size_t>(h), n - 1);
  if (k + 1 == n) return sorted[k];
  return lerp(sorted[k], sorted[k + 1], h - static_cast<double>(k));
}

Summary summarize(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("summarize: empty sample");
  require_finite(values, "summarize");
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  Summary r;
  r.n = s.size();
  r.min = s.front();
  r.max = s.back();
  r.median = quantile_sorted(s, 0.5);
  r.q25 = quantile_sorted(s, 0.25);
  r.q75 = quantile_sorted(s, 0.75);
  const auto n = static_cast<double>(r.n);
  // Two passes: the mean, refined by the mean residual; then the corrected sum of squares
  // Σ(x − m)² − (Σ(x − m))² / n, whose second term removes the first pass's rounding.
  double sum = 0;
  for (double x : s) sum += x;
  double m = sum / n, res = 0;
  for (double x : s) res += x - m;
  m += res / n;
  r.mean = std::clamp(m, r.min, r.max);  // rounding never leaves the sample's range
  if (r.n == 1) {
    r.std = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double ss = 0, c = 0;
  for (double x : s) {
    const double d = x - r.mean;
    ss += d * d;
    c += d;
  }
  r.std = std::sqrt(std::max(0.0, ss - c * c / n) / (n - 1));
  return r;
}

std::optional<Interval> bootstrap_median_interval(std::span<const double> values, std::uint64_t seed,
                                                  const std::atomic<bool>& stop, std::size_t resamples,
                                                  double level) {
  if (values.empty()) throw std::invalid_argument("bootstrap_median_interval: empty sample");
  if (resamples == 0) throw std::invalid_argument("bootstrap_median_interval: resamples must be >= 1");
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument("bootstrap_median_interval: level must be in (0, 1)");
  require_finite(values, "bootstrap_median_interval");
  const std::size_t n = values.size();
  std::vector<double> medians(resamples);
  const auto stopped = [&stop] { return stop.load(std::memory_order_relaxed); };
  if (!counting_applies(values)) {
    std::vector<double> draw(n);
    for (std::size_t r = 0; r < resamples; ++r) {
      if (stopped()) return std::nullopt;
      for (std::size_t j = 0; j < n; ++j) draw[j] = values[index_below(counter_bits(seed, r, j, 0), n)];
      medians[r] = median_in_place(draw);
    }
  } else {
    // The same draws counted per value instead of copied and selected from: the resample's
    // order statistics, hence its median, are the same values.
    std::vector<std::uint32_t> order(n), drawn(n);
    std::iota(order.begin(), order.end(), std::uint32_t{0});
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return values[a] < values[b]; });
    for (std::size_t r = 0; r < resamples; ++r) {
      if (stopped()) return std::nullopt;
      std::fill(drawn.begin(), drawn.end(), 0u);
      for (std::size_t j = 0; j < n; ++j) ++drawn[index_below(counter_bits(seed, r, j, 0), n)];
      medians[r] = median_of_counts(drawn, order, values);
    }
  }
  std::sort(medians.begin(), medians.end());
  return Interval{quantile_sorted(medians, (1.0 - level) / 2.0), quantile_sorted(medians, (1.0 + level) / 2.0)};
}

Interval bootstrap_median_interval(std::span<const double> values, std::uint64_t seed, std::size_t resamples,
                                   double level) {
  const std::atomic<bool> never{false};
  return *bootstrap_median_interval(values, seed, never, resamples, level);
}

SignedRank wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("wilcoxon_signed_rank: x and y differ in size");
  require_finite(x, "wilcoxon_signed_rank");
  require_finite(y, "wilcoxon_signed_rank");
  std::vector<double> d;
  d.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    if (const double di = x[i] - y[i]; di != 0.0) d.push_back(di);  // zero method 'wilcox'
  SignedRank out;
  const std::size_t n = d.size();
  out.n = n;
  if (n == 0) return out;

  // Ranks of |d| (1-based), each tie group given its average rank; tie_term = Σ t(t² − 1).
  std::sort(d.begin(), d.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  double tie_term = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && std::fabs(d[j]) == std::fabs(d[i])) ++j;
    const double rank = static_cast<double>(i + 1 + j) / 2.0;  // mean of i+1 … j, a half-integer
    for (std::size_t k = i; k < j; ++k) (d[k] > 0 ? out.w_plus : out.w_minus) += rank;
    const auto t = static_cast<double>(j - i);
    tie_term += t * (t * t - 1);
    i = j;
  }
  out.statistic = std::min(out.w_plus, out.w_minus);
  const auto nd = static_cast<double>(n);

  if (n <= 50 && tie_term == 0) {
    // Exact: count[s] = number of subsets of the ranks {1..n} summing to s (at most 2⁵⁰, exact
    // in a double). By symmetry P(W+ ≤ w) = P(W+ ≥ N − w), so the two-sided p is
    // 2 P(W+ ≤ min(W+, W−)), capped at 1.
    const std::size_t total = n * (n + 1) / 2;
    std::vector<std::uint64_t> count(total + 1, 0);
    count[0] = 1;
    for (std::size_t k = 1; k <= n; ++k)
      for (std::size_t s = k * (k + 1) / 2; s >= k; --s) count[s] += count[s - k];
    const auto w = static_cast<std::size_t>(out.statistic);
    std::uint64_t below = 0;
    for (std::size_t s = 0; s <= w; ++s) below += count[s];
    out.p_value = std::min(1.0, 2.0 * std::ldexp(static_cast<double>(below), -static_cast<int>(n)));
    out.exact = true;
    return out;
  }
  // Normal approximation with tie correction, no continuity correction. The variance is
  // (n(n+1)(2n+1) − Σ t(t²−1)/2) / 24: integers until the one division, as SciPy computes it.
  const double mean = nd * (nd + 1) * 0.25;
  const double var = (nd * (nd + 1) * (2 * nd + 1) - 0.5 * tie_term) / 24;
  const double z = (out.w_plus - mean) / std::sqrt(var);
  out.p_value = std::min(1.0, std::erfc(std::fabs(z) * (std::numbers::sqrt2 / 2)));  // 2 Φ(−|z|)
  return out;
}

Interval wilson_interval(std::size_t count, std::size_t n, double z) {
  if (n == 0 || count > n) throw std::invalid_argument("wilson_interval: needs 0 <= count <= n, n >= 1");
  const double N = static_cast<double>(n), p = static_cast<double>(count) / N, z2 = z * z;
  // (6.1), in its order of operations.
  const double center = p + z2 / (2.0 * N);
  const double half = z * std::sqrt(p * (1.0 - p) / N + z2 / (4.0 * N * N));
  const double denominator = 1.0 + z2 / N;
  // At p̂ = 0 (or 1) the end is 0 (or 1) but for a rounding of center − half: exact here.
  const double low = count == 0 ? 0.0 : (center - half) / denominator;
  const double high = count == n ? 1.0 : (center + half) / denominator;
  return {std::clamp(low, 0.0, 1.0), std::clamp(high, 0.0, 1.0)};
}

double sign_test_p(std::size_t untied, std::size_t better) {
  if (better > untied) throw std::invalid_argument("sign_test_p: better > untied");
  if (untied == 0) return 1.0;
  const std::size_t k = std::min(better, untied - better);
  // P(X <= k) = I_{1/2}(m − k, k + 1) (6.2): the plain sum of C(m, i) 2⁻ᵐ overflows past m ≈ 1030.
  const double tail = boost::math::ibeta(static_cast<double>(untied - k), static_cast<double>(k + 1), 0.5);
  return std::min(1.0, 2.0 * tail);
}

}  // namespace sgfpt::stats
