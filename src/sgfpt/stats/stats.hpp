/// @file
/// Descriptive statistics and paired tests for suites (docs/suites.md, "Statistics"): order
/// statistics and moments of a sample, a percentile-bootstrap interval of its median drawn from
/// the counter-based generator (reproducible byte for byte wherever it is computed), and the
/// two-sided Wilcoxon signed-rank test. Inputs are finite doubles; no I/O. The definitions are
/// docs/statistics.md's (cited by section); a violated precondition (an empty sample, p or level
/// out of range, a non-finite value) throws std::invalid_argument.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace sgfpt::stats {

/// The p-quantile (0 <= p <= 1) of a sample sorted ascending, by linear interpolation between
/// order statistics at h = (n − 1) p (NumPy's default, Hyndman–Fan type 7; exact at the order
/// statistics). n >= 1 (docs/statistics.md §1).
double quantile_sorted(std::span<const double> sorted, double p);

/// A sample's order statistics and moments; `std` has ddof = 1 (NaN for n = 1); the quantiles
/// are quantile_sorted's (docs/statistics.md §2).
struct Summary {
  std::size_t n = 0;  ///< sample size
  double median = 0;  ///< the 0.5 quantile
  double q25 = 0;     ///< the 0.25 quantile
  double q75 = 0;     ///< the 0.75 quantile
  double mean = 0;    ///< arithmetic mean
  double std = 0;     ///< standard deviation, ddof = 1
  double min = 0;     ///< smallest value
  double max = 0;     ///< largest value
};
/// The summary of `values` (any order; n >= 1).
Summary summarize(std::span<const double> values);

/// A two-sided interval.
struct Interval {
  double low = 0;   ///< lower end
  double high = 0;  ///< upper end
};
/// The percentile-bootstrap interval of the median at `level`: `resamples` resamples of n values
/// drawn with replacement, index j of resample r from counter_bits(seed, r, j, 0); the interval's
/// ends are the (1 ± level)/2 quantiles (quantile_sorted) of the resampled medians. n >= 1.
/// The index is floor(counter_bits(seed, r, j, 0) · n / 2⁶⁴), the high word of the 128-bit
/// product (Lemire's multiply-shift; bias below n / 2⁶⁴); a resample's median is its type-7
/// median. A pure function of (values in their order, seed, resamples, level), byte for byte
/// (docs/statistics.md §3). 0 < level < 1, resamples >= 1.
Interval bootstrap_median_interval(std::span<const double> values, std::uint64_t seed,
                                   std::size_t resamples = 2000, double level = 0.95);
/// The same interval, or nullopt once `stop` is seen true: it is polled before each resample
/// (n draws: milliseconds for a million values), so that a signal stops a long one at once.
std::optional<Interval> bootstrap_median_interval(std::span<const double> values, std::uint64_t seed,
                                                  const std::atomic<bool>& stop, std::size_t resamples = 2000,
                                                  double level = 0.95);

/// The result of the two-sided Wilcoxon signed-rank test of paired samples x, y (d = x − y; zero differences
/// dropped, ties given their average rank): the exact distribution of W+ when n <= 50 and no
/// ties, otherwise the normal approximation with tie correction (no continuity correction), as
/// scipy.stats.wilcoxon's defaults do where their rules agree (docs/statistics.md §4): SciPy 1.10
/// decides by the number of pairs before dropping zeros (<= 50: exact), falls back to the
/// approximation when any difference is zero, and keeps the exact distribution with ties
/// (truncating W+ to an integer); we decide by the non-zero differences and use the exact
/// distribution only without ties. All differences zero (or no pairs): n = 0, p = 1 (SciPy raises
/// or returns NaN). x and y of different sizes throw std::invalid_argument.
struct SignedRank {
  std::size_t n = 0;          ///< pairs with a non-zero difference
  double w_plus = 0;          ///< sum of the ranks of the positive differences
  double w_minus = 0;         ///< sum of the ranks of the negative differences
  double statistic = 0;       ///< min(W+, W−), SciPy's statistic
  double p_value = 1;         ///< two-sided; 1 when n = 0
  bool exact = false;         ///< the exact distribution was used
};
/// The two-sided Wilcoxon signed-rank test of paired samples x, y (see SignedRank).
SignedRank wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y);

/// The z of a two-sided 95 % interval, Φ⁻¹(0.975).
inline constexpr double kZ95 = 1.959963984540054;

/// The Wilson score interval of the proportion p̂ = count / n (docs/statistics.md §6.1):
/// (p̂ + z²/(2n) ± z·√(p̂(1 − p̂)/n + z²/(4n²))) / (1 + z²/n), in [0, 1]; at p̂ = 0 the lower end
/// is 0 and at p̂ = 1 the upper end 1 exactly (the formula's, but for a rounding). n >= 1, count <= n.
Interval wilson_interval(std::size_t count, std::size_t n, double z = kZ95);

/// The exact two-sided sign test of `better` successes in `untied` pairs against p = 1/2
/// (docs/statistics.md §6.2): min(1, 2 P(X <= min(b, m − b))), X ~ Binomial(m, 1/2), from the
/// regularised incomplete beta function (Boost.Math; relative error near 1e-15 for any m).
/// m = 0 gives 1. better <= untied.
double sign_test_p(std::size_t untied, std::size_t better);

}  // namespace sgfpt::stats
