// The statistics core (sgfpt/stats/stats.hpp, docs/statistics.md) against independent sources:
// textbook formulas and published examples typed in here, and scipy.stats.wilcoxon run on cases
// written by the test. No expected value comes from the code under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <sgfpt/stats/counter_rng.hpp>
#include <sgfpt/stats/stats.hpp>

namespace st = sgfpt::stats;

namespace {

// A standard normal draw of the counter (seed, i, w): Box–Muller on counter_bits; test data only.
double normal(std::uint64_t seed, std::uint64_t i, std::uint64_t w = 0) {
  const double u1 = st::unit_interval(st::counter_bits(seed, i, w, 1));
  const double u2 = st::unit_interval(st::counter_bits(seed, i, w, 2));
  return std::sqrt(-2 * std::log(1 - u1)) * std::cos(2 * 3.141592653589793 * u2);
}

std::vector<double> normal_sample(std::uint64_t seed, std::size_t n, double shift = 0) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = shift + normal(seed, i);
  return v;
}

}  // namespace

// ---- quantiles and summaries ---------------------------------------------------------------

TEST(StatsQuantile, NumPyDocumentedExamples) {
  // numpy.percentile / numpy.quantile docs: a = [[10, 7, 4], [3, 2, 1]]; percentile(a, 50) = 3.5,
  // along axis 0 [6.5, 4.5, 2.5], along axis 1 [7., 2.].
  const std::vector<double> all = {1, 2, 3, 4, 7, 10};
  EXPECT_EQ(st::quantile_sorted(all, 0.5), 3.5);
  EXPECT_EQ(st::quantile_sorted(std::vector<double>{3, 10}, 0.5), 6.5);
  EXPECT_EQ(st::quantile_sorted(std::vector<double>{2, 7}, 0.5), 4.5);
  EXPECT_EQ(st::quantile_sorted(std::vector<double>{1, 4}, 0.5), 2.5);
  EXPECT_EQ(st::quantile_sorted(std::vector<double>{4, 7, 10}, 0.5), 7.0);
  EXPECT_EQ(st::quantile_sorted(std::vector<double>{1, 2, 3}, 0.5), 2.0);
}

TEST(StatsQuantile, TypeSevenByHand) {
  // h = (n − 1) p; x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]), worked by hand for x = 1, 2, 3, 4.
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_EQ(st::quantile_sorted(x, 0.0), 1.0);
  EXPECT_EQ(st::quantile_sorted(x, 0.25), 1.75);  // h = 0.75
  EXPECT_EQ(st::quantile_sorted(x, 0.5), 2.5);    // h = 1.5
  EXPECT_EQ(st::quantile_sorted(x, 0.75), 3.25);  // h = 2.25
  EXPECT_EQ(st::quantile_sorted(x, 1.0), 4.0);
  // The formula itself on an irregular sample at irregular p.
  const std::vector<double> y = {-3.5, -0.25, 0.1, 2.0, 2.0, 7.75, 1e3};
  for (double p : {0.01, 0.1, 0.333, 0.5, 0.9, 0.999}) {
    const double h = 6 * p;
    const double lo = std::floor(h);
    const auto k = static_cast<std::size_t>(lo);
    EXPECT_NEAR(st::quantile_sorted(y, p), y[k] + (h - lo) * (y[k + 1] - y[k]), 1e-12 * 1e3) << p;
  }
  // Exact at order statistics: h integer gives the element itself, bit for bit.
  const std::vector<double> z = {0.1, 0.2, 1.0 / 3, 1e300, 1.7976931348623157e308};
  for (int k = 0; k <= 4; ++k) EXPECT_EQ(st::quantile_sorted(z, k / 4.0), z[static_cast<std::size_t>(k)]);
  EXPECT_EQ(st::quantile_sorted(std::vector<double>{42.5}, 0.3), 42.5);
}

TEST(StatsQuantile, RejectsBadArguments) {
  EXPECT_THROW(st::quantile_sorted(std::vector<double>{}, 0.5), std::invalid_argument);
  EXPECT_THROW(st::quantile_sorted(std::vector<double>{1, 2}, -0.1), std::invalid_argument);
  EXPECT_THROW(st::quantile_sorted(std::vector<double>{1, 2}, 1.1), std::invalid_argument);
  EXPECT_THROW(st::quantile_sorted(std::vector<double>{1, 2}, std::nan("")), std::invalid_argument);
}

TEST(StatsSummary, TextbookSample) {
  // 2, 4, 4, 4, 5, 5, 7, 9 (any order): mean 5, Σ(x − 5)² = 32, so std (ddof 1) = sqrt(32/7);
  // sorted, q25 at h = 1.75 is 4, median at h = 3.5 is 4.5, q75 at h = 5.25 is 5.5.
  const std::vector<double> v = {5, 9, 2, 4, 7, 4, 5, 4};
  const st::Summary s = st::summarize(v);
  EXPECT_EQ(s.n, 8u);
  EXPECT_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.std, std::sqrt(32.0 / 7.0), 1e-15);
  EXPECT_EQ(s.median, 4.5);
  EXPECT_EQ(s.q25, 4.0);
  EXPECT_EQ(s.q75, 5.5);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(StatsSummary, LargeOffsetKeepsTheVariance) {
  // 1e9 + (4, 7, 13, 16): mean 1e9 + 10, sample variance 30 (Σ(x − m)² = 36 + 9 + 9 + 36 = 90,
  // / 3); the one-pass Σx² − n m² loses it to cancellation.
  const std::vector<double> v = {1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16};
  const st::Summary s = st::summarize(v);
  EXPECT_EQ(s.mean, 1e9 + 10);
  EXPECT_NEAR(s.std, std::sqrt(30.0), 1e-12 * std::sqrt(30.0));
}

TEST(StatsSummary, SingleAndConstantSamples) {
  const st::Summary one = st::summarize(std::vector<double>{-2.25});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, -2.25);
  EXPECT_EQ(one.median, -2.25);
  EXPECT_EQ(one.q25, -2.25);
  EXPECT_EQ(one.q75, -2.25);
  EXPECT_EQ(one.min, -2.25);
  EXPECT_EQ(one.max, -2.25);
  EXPECT_TRUE(std::isnan(one.std));
  const st::Summary c = st::summarize(std::vector<double>(7, 0.1));  // 0.1 · 7 is not exact
  EXPECT_EQ(c.mean, 0.1);
  EXPECT_EQ(c.std, 0.0);
  EXPECT_EQ(c.median, 0.1);
  EXPECT_THROW(st::summarize(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(st::summarize(std::vector<double>{1, INFINITY}), std::invalid_argument);
}

// ---- the bootstrap interval of the median --------------------------------------------------

TEST(StatsBootstrap, HandCheckableCases) {
  // n = 1: every resample is the value itself; a constant sample: every median is c.
  const st::Interval one = st::bootstrap_median_interval(std::vector<double>{3.75}, 1);
  EXPECT_EQ(one.low, 3.75);
  EXPECT_EQ(one.high, 3.75);
  const st::Interval c = st::bootstrap_median_interval(std::vector<double>(9, -0.3), 2);
  EXPECT_EQ(c.low, -0.3);
  EXPECT_EQ(c.high, -0.3);
  // n = 2, values a < b: a resample's median is a (prob. 1/4), (a + b)/2 (1/2) or b (1/4); of
  // 2000 resamples about 500 are a and 500 are b, so the 2.5 % and 97.5 % quantiles are a and b.
  const st::Interval two = st::bootstrap_median_interval(std::vector<double>{1.0, 5.0}, 3);
  EXPECT_EQ(two.low, 1.0);
  EXPECT_EQ(two.high, 5.0);
  // One resample: the interval is that resample's median, its indices drawn as documented,
  // floor(counter_bits(seed, 0, j, 0) · n / 2⁶⁴).
  const std::vector<double> v = {10, 20, 30, 40, 50};
  std::vector<double> draw;
  for (std::uint64_t j = 0; j < v.size(); ++j) {
    const long double u = std::ldexp(static_cast<long double>(st::counter_bits(11, 0, j, 0)), -64);
    draw.push_back(v[static_cast<std::size_t>(std::floor(u * v.size()))]);
  }
  std::sort(draw.begin(), draw.end());
  const st::Interval single = st::bootstrap_median_interval(v, 11, 1, 0.5);
  EXPECT_EQ(single.low, draw[2]);
  EXPECT_EQ(single.high, draw[2]);
}

TEST(StatsBootstrap, ContainsTheMedianAndNarrowsWithN) {
  double previous = INFINITY;
  for (std::size_t n : {20u, 200u, 2000u}) {
    const std::vector<double> v = normal_sample(5, n, 3.0);
    const st::Summary s = st::summarize(v);
    const st::Interval iv = st::bootstrap_median_interval(v, 99);
    EXPECT_LE(iv.low, s.median) << n;
    EXPECT_GE(iv.high, s.median) << n;
    EXPECT_LT(iv.low, iv.high) << n;
    // The width shrinks like 1/sqrt(n): a factor 10 in n is about 3 in width.
    EXPECT_LT(iv.high - iv.low, previous / 2) << n;
    previous = iv.high - iv.low;
  }
}

TEST(StatsBootstrap, ReproducibleAcrossCallsAndThreads) {
  const std::vector<double> v = normal_sample(8, 301);
  const st::Interval ref = st::bootstrap_median_interval(v, 2024, 1500, 0.9);
  const st::Interval again = st::bootstrap_median_interval(v, 2024, 1500, 0.9);
  EXPECT_EQ(std::memcmp(&ref, &again, sizeof ref), 0);
  std::vector<st::Interval> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = st::bootstrap_median_interval(v, 2024, 1500, 0.9); });
  for (std::thread& t : threads) t.join();
  for (const st::Interval& g : got) EXPECT_EQ(std::memcmp(&ref, &g, sizeof ref), 0);
  // The seed matters (on few distinct medians two seeds may agree, not five).
  const std::vector<double> w = {1, 2, 4, 8, 16, 32};
  const st::Interval w0 = st::bootstrap_median_interval(w, 0, 9, 0.5);
  bool differs = false;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const st::Interval ws = st::bootstrap_median_interval(w, seed, 9, 0.5);
    differs = differs || ws.low != w0.low || ws.high != w0.high;
  }
  EXPECT_TRUE(differs);
}

namespace {

// The interval as selection computes it, as the library did before it counted draws (issue 33):
// each resample copied, its median by nth_element and min_element. The library's bytes must not
// change (stats.csv and compare.csv are compared across versions).
st::Interval bootstrap_by_selection(const std::vector<double>& v, std::uint64_t seed, std::size_t resamples,
                                    double level) {
  const std::size_t n = v.size();
  std::vector<double> draw(n), medians(resamples);
  for (std::size_t r = 0; r < resamples; ++r) {
    for (std::size_t j = 0; j < n; ++j) {
      __extension__ using u128 = unsigned __int128;
      draw[j] = v[static_cast<std::size_t>((static_cast<u128>(st::counter_bits(seed, r, j, 0)) * n) >> 64)];
    }
    const double h = static_cast<double>(n - 1) * 0.5;
    const auto k = static_cast<std::size_t>(h);
    std::nth_element(draw.begin(), draw.begin() + static_cast<long>(k), draw.end());
    const double lo = draw[k];
    if (k + 1 == n || h == static_cast<double>(k)) {
      medians[r] = lo;
      continue;
    }
    const double hi = *std::min_element(draw.begin() + static_cast<long>(k) + 1, draw.end());
    medians[r] = lo + (h - static_cast<double>(k)) * (hi - lo);
  }
  std::sort(medians.begin(), medians.end());
  return {st::quantile_sorted(medians, (1.0 - level) / 2.0), st::quantile_sorted(medians, (1.0 + level) / 2.0)};
}

bool same_bits(const st::Interval& a, const st::Interval& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(StatsBootstrap, TheSameBytesAsSelection) {
  // Distinct values, heavy ties, negative values, zeros of one sign, odd and even n.
  for (std::size_t n : {1u, 2u, 3u, 4u, 7u, 10u, 51u, 100u, 257u}) {
    std::vector<std::vector<double>> samples{normal_sample(n, n, 2.0), {}, {}, {}};
    for (std::size_t i = 0; i < n; ++i) {
      samples[1].push_back(std::round(normal(3, i)));                 // few distinct values
      samples[2].push_back(-std::fabs(normal(4, i)) * 1e-300);        // tiny negatives
      samples[3].push_back(i % 3 == 0 ? 0.0 : std::fabs(normal(6, i)));  // +0.0 among positives
    }
    for (const std::vector<double>& v : samples)
      for (const auto& [seed, resamples, level] : {std::tuple{1ull, 2000u, 0.95}, {77ull, 1u, 0.5}, {9ull, 333u, 0.9}})
        EXPECT_TRUE(same_bits(st::bootstrap_median_interval(v, seed, resamples, level),
                              bootstrap_by_selection(v, seed, resamples, level)))
            << "n = " << n << ", seed " << seed;
  }
  // -0.0 and 0.0 together: which one selection leaves where decides the median's sign.
  const std::vector<double> zeros = {0.0, -0.0, 0.0, -0.0, 1.0, -1.0, -0.0, 0.0};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const st::Interval got = st::bootstrap_median_interval(zeros, seed, 50, 0.5);
    const st::Interval want = bootstrap_by_selection(zeros, seed, 50, 0.5);
    EXPECT_TRUE(same_bits(got, want)) << seed << ": " << got.low << " " << want.low;
  }
}

TEST(StatsBootstrap, StopsWhenAskedAndOtherwiseAgrees) {
  const std::vector<double> v = normal_sample(12, 5000);
  std::atomic<bool> stop{true};
  EXPECT_FALSE(st::bootstrap_median_interval(v, 5, stop).has_value());
  // Asked during the call: it returns within a resample (5000 draws), long before its 2000 are done.
  stop = false;
  std::thread asker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  const std::optional<st::Interval> stopped = st::bootstrap_median_interval(v, 5, stop, 1'000'000);
  asker.join();
  EXPECT_FALSE(stopped.has_value());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  stop = false;
  const std::optional<st::Interval> full = st::bootstrap_median_interval(v, 5, stop);
  ASSERT_TRUE(full.has_value());
  EXPECT_TRUE(same_bits(*full, st::bootstrap_median_interval(v, 5)));
}

TEST(StatsBootstrap, RejectsBadArguments) {
  const std::vector<double> v = {1, 2, 3};
  EXPECT_THROW(st::bootstrap_median_interval(std::vector<double>{}, 1), std::invalid_argument);
  EXPECT_THROW(st::bootstrap_median_interval(v, 1, 0), std::invalid_argument);
  EXPECT_THROW(st::bootstrap_median_interval(v, 1, 100, 0.0), std::invalid_argument);
  EXPECT_THROW(st::bootstrap_median_interval(v, 1, 100, 1.0), std::invalid_argument);
  EXPECT_THROW(st::bootstrap_median_interval(std::vector<double>{1, NAN}, 1), std::invalid_argument);
}

// ---- the Wilcoxon signed-rank test: published examples -------------------------------------

TEST(StatsWilcoxon, HollanderWolfeDepressionExample) {
  // Hollander & Wolfe (1973), Nonparametric Statistical Methods, p. 29 f. (the example of R's
  // wilcox.test help page): Hamilton depression scale of 9 patients at the first (x) and second
  // (y) visit. Published: V = W+ = 40, one-sided ("greater") exact p = 0.01953 = 10/512, so the
  // two-sided exact p is 20/512; W− = 45 − 40 = 5.
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const st::SignedRank r = st::wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.n, 9u);
  EXPECT_EQ(r.w_plus, 40.0);
  EXPECT_EQ(r.w_minus, 5.0);
  EXPECT_EQ(r.statistic, 5.0);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.p_value, 20.0 / 512.0);
  EXPECT_NEAR(r.p_value / 2, 0.01953, 5e-6);
}

TEST(StatsWilcoxon, DarwinCornExampleOfSciPyDocs) {
  // scipy.stats.wilcoxon's documented example (Darwin's cross- vs self-fertilised corn, from
  // Fisher's Design of Experiments): statistic 24.0, exact p 0.041259765625; method='approx'
  // p 0.04088813291185591 (with n = 15 the test here uses the exact distribution).
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const std::vector<double> zero(d.size(), 0.0);
  const st::SignedRank r = st::wilcoxon_signed_rank(d, zero);
  EXPECT_EQ(r.statistic, 24.0);
  EXPECT_EQ(r.w_plus, 96.0);  // the documented one-sided statistic
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.p_value, 0.041259765625);
}

TEST(StatsWilcoxon, ZerosTiesAndEdgeCases) {
  // Differences 15, −7, 5, 20, 0, −9, 17, −12, 5, −10: the zero is dropped (n = 9), the two 5s
  // share rank 1.5; W+ = 1.5 + 1.5 + 7 + 8 + 9 = 27, W− = 3 + 4 + 5 + 6 = 18. With a tie the
  // normal approximation applies: var = 9·10·19/24 − (2³ − 2)/48 = 71.125.
  const std::vector<double> x = {125, 115, 130, 140, 140, 115, 140, 125, 140, 135};
  const std::vector<double> y = {110, 122, 125, 120, 140, 124, 123, 137, 135, 145};
  const st::SignedRank r = st::wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.n, 9u);
  EXPECT_EQ(r.w_plus, 27.0);
  EXPECT_EQ(r.w_minus, 18.0);
  EXPECT_EQ(r.statistic, 18.0);
  EXPECT_FALSE(r.exact);
  const double z = (27 - 22.5) / std::sqrt(71.125);
  EXPECT_NEAR(r.p_value, 2 * 0.5 * std::erfc(z / std::sqrt(2.0)), 1e-15);
  // n = 1: P(W+ <= 0) = 1/2, two-sided p = 1. All positive, n = 20: p = 2 / 2²⁰.
  EXPECT_EQ(st::wilcoxon_signed_rank(std::vector<double>{2}, std::vector<double>{1}).p_value, 1.0);
  std::vector<double> up(20), zeros(20, 0.0);
  for (std::size_t i = 0; i < up.size(); ++i) up[i] = 1.0 + static_cast<double>(i);
  const st::SignedRank all = st::wilcoxon_signed_rank(up, zeros);
  EXPECT_EQ(all.w_minus, 0.0);
  EXPECT_EQ(all.w_plus, 210.0);
  EXPECT_EQ(all.p_value, 2.0 / 1048576.0);
  // All differences zero, or no pairs: n = 0, p = 1.
  const st::SignedRank none = st::wilcoxon_signed_rank(std::vector<double>{1, 2}, std::vector<double>{1, 2});
  EXPECT_EQ(none.n, 0u);
  EXPECT_EQ(none.p_value, 1.0);
  EXPECT_EQ(st::wilcoxon_signed_rank(std::vector<double>{}, std::vector<double>{}).p_value, 1.0);
  EXPECT_THROW(st::wilcoxon_signed_rank(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
}

// ---- the Wilcoxon signed-rank test against SciPy -------------------------------------------

namespace {

struct Case {
  std::string name;
  std::string method;  // "auto", "approx", or "exact" (SciPy on the non-zero pairs, see below)
  std::vector<double> x, y;
};

// Differences on a grid of k steps (ties), with every `zero_every`-th pair equal (zeros).
Case grid_case(std::string name, std::string method, std::uint64_t seed, std::size_t n, int k, std::size_t zero_every) {
  Case c{std::move(name), std::move(method), {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    const double base = 10 + std::round(normal(seed, i, 3) * 8) / 8;  // dyadic: x − y is exact
    double step = std::round(normal(seed, i) * k / 2.0);
    if (step == 0) step = 1;
    if (zero_every != 0 && i % zero_every == 0) step = 0;
    c.x.push_back(base + step * 0.5);
    c.y.push_back(base);
  }
  return c;
}

// Continuous differences (no ties), shifted by `shift`; every `zero_every`-th pair equal.
Case smooth_case(std::string name, std::string method, std::uint64_t seed, std::size_t n, double shift,
                 std::size_t zero_every = 0) {
  Case c{std::move(name), std::move(method), {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    c.y.push_back(normal(seed, i, 1));
    c.x.push_back(zero_every != 0 && i % zero_every == 0 ? c.y.back() : normal(seed, i, 2) + shift);
  }
  return c;
}

std::vector<Case> scipy_cases() {
  std::vector<Case> cases;
  // Both rules take the exact distribution (no zeros, no ties, n <= 50) ...
  for (std::size_t n : {5u, 10u, 20u, 30u, 50u}) cases.push_back(smooth_case("exact" + std::to_string(n), "auto", 41 + n, n, 0.4));
  cases.push_back(smooth_case("exact-center", "auto", 7, 4, 0.0));
  cases.push_back({"center", "auto", {1, -2, -3, 4}, {0, 0, 0, 0}});  // W+ = 5 = N/2: p = 1
  // ... or the normal approximation (n > 50), also far in the tail.
  for (std::size_t n : {60u, 200u}) cases.push_back(smooth_case("approx" + std::to_string(n), "auto", 43 + n, n, 0.3));
  cases.push_back(smooth_case("approx200-tail", "auto", 3, 200, 3.0));
  cases.push_back(grid_case("ties80", "auto", 5, 80, 6, 0));
  cases.push_back(grid_case("ties-zeros120", "auto", 6, 120, 6, 7));
  // Zeros and ties with n <= 50: SciPy's auto turns to the approximation because of the zeros,
  // and so do we because of the ties.
  cases.push_back(grid_case("ties-zeros30", "auto", 8, 30, 6, 5));
  // Where the rules differ. Ties, n <= 50: SciPy's auto keeps the exact distribution, we take the
  // approximation; compare with method='approx'.
  cases.push_back(grid_case("ties12", "approx", 9, 12, 4, 0));
  cases.push_back(grid_case("ties40", "approx", 10, 40, 8, 0));
  // Zeros without ties, at most 50 non-zero differences: SciPy's auto (and its method='exact')
  // turn to the approximation, we take the exact distribution of the non-zero ones; compare with
  // method='exact' on the non-zero pairs (zero_method='wilcox' drops them anyway).
  cases.push_back(smooth_case("zeros15", "exact", 11, 15, 0.5, 4));
  cases.push_back(smooth_case("zeros45", "exact", 12, 45, 0.2, 9));
  cases.push_back(smooth_case("zeros58", "exact", 13, 58, 0.3, 6));  // 58 pairs, 48 non-zero
  return cases;
}

const char* const kScript = R"(import sys, warnings
import numpy as np
from scipy.stats import wilcoxon
warnings.simplefilter('ignore')
lines = open(sys.argv[1]).read().split('\n')
out = []
i = 0
while i + 2 < len(lines) and lines[i]:
    name, method = lines[i].split()
    x = np.array([float(v) for v in lines[i + 1].split()])
    y = np.array([float(v) for v in lines[i + 2].split()])
    # SciPy's own choice on the full pairs, to show where it differs from ours
    auto = wilcoxon(x, y, zero_method='wilcox', correction=False, alternative='two-sided').pvalue
    if method == 'exact':
        keep = (x - y) != 0
        x, y = x[keep], y[keep]
    r = wilcoxon(x, y, zero_method='wilcox', correction=False, alternative='two-sided', method=method)
    out.append('%s %r %r %r' % (name, float(r.statistic), float(r.pvalue), float(auto)))
    i += 3
open(sys.argv[2], 'w').write('\n'.join(out) + '\n')
)";

std::string scratch_dir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sgfpt_test_stats_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace

TEST(StatsWilcoxon, AgreesWithSciPy) {
  if (std::system("/usr/bin/python3 -c 'import scipy.stats' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 cannot import scipy (scripts/install-deps.sh installs python3-scipy)";
  const std::string dir = scratch_dir();
  const std::vector<Case> cases = scipy_cases();
  {
    std::ofstream script(dir + "/wilcoxon.py");
    script << kScript;
    std::ofstream in(dir + "/cases.txt");
    char buf[32];
    for (const Case& c : cases) {
      in << c.name << ' ' << c.method << '\n';
      for (const std::vector<double>* v : {&c.x, &c.y}) {
        for (double e : *v) {
          std::snprintf(buf, sizeof buf, "%.17g ", e);  // round-trips every double
          in << buf;
        }
        in << '\n';
      }
    }
  }
  const std::string cmd = "/usr/bin/python3 " + dir + "/wilcoxon.py " + dir + "/cases.txt " + dir + "/scipy.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream out(dir + "/scipy.txt");
  std::size_t checked = 0;
  int exact_cases = 0;
  double max_rel = 0;
  for (const Case& c : cases) {
    std::string name, stat_text, p_text, auto_text;
    ASSERT_TRUE(out >> name >> stat_text >> p_text >> auto_text) << c.name;
    ASSERT_EQ(name, c.name);
    const double stat = std::strtod(stat_text.c_str(), nullptr), p = std::strtod(p_text.c_str(), nullptr);
    const st::SignedRank r = st::wilcoxon_signed_rank(c.x, c.y);
    EXPECT_EQ(r.statistic, stat) << c.name;  // half-integer rank sums: exact in both
    // Exact p: both are sums of counts / 2ⁿ (SciPy's pmf halves at each step), exact in doubles,
    // so they agree to the last bit. Approximate p: z is computed alike (integers up to the one
    // division and sqrt), and SciPy's 2·ndtr(−|z|) (Cephes) and std::erfc differ by a few ulps,
    // times z² in the far tail (Cephes takes exp(−x²) of a rounded x²): 1e-12 covers |z| ≲ 100.
    EXPECT_NEAR(r.p_value, p, 1e-12 * p) << c.name << " exact=" << r.exact;
    EXPECT_EQ(r.exact, c.method == "exact" || (c.method == "auto" && c.name.rfind("exact", 0) == 0) ||
                           c.name == "center")
        << c.name;
    // The documented difference of the rules: SciPy's default gives another p exactly where we
    // name a method (ties or zeros with n <= 50).
    const double p_auto = std::strtod(auto_text.c_str(), nullptr);
    if (c.method == "auto")
      EXPECT_EQ(p_auto, p) << c.name;
    else
      EXPECT_GT(std::fabs(p_auto - p), 1e-6 * p) << c.name;
    max_rel = std::max(max_rel, std::fabs(r.p_value - p) / p);
    exact_cases += r.exact;
    ++checked;
  }
  EXPECT_EQ(checked, cases.size());
  EXPECT_GE(exact_cases, 10);
  std::printf("%zu cases, largest relative difference of p from SciPy's: %.3g\n", checked, max_rel);
  std::filesystem::remove_all(dir);
}

// Newcombe (1998), "Two-sided confidence intervals for the single proportion: comparison of
// seven methods", Statistics in Medicine 17, table I, method 3 (the score interval without
// continuity correction), to its four printed decimals.
TEST(StatsWilson, NewcombesPublishedExamples) {
  struct Example {
    std::size_t r, n;
    double low, high;
  };
  for (const Example& e : {Example{81, 263, 0.2553, 0.3662}, Example{15, 148, 0.0624, 0.1605},
                           Example{0, 20, 0.0, 0.1611}, Example{1, 29, 0.0061, 0.1718}}) {
    const st::Interval w = st::wilson_interval(e.r, e.n);
    EXPECT_NEAR(w.low, e.low, 5e-5) << e.r << "/" << e.n;
    EXPECT_NEAR(w.high, e.high, 5e-5) << e.r << "/" << e.n;
  }
}

TEST(StatsWilson, EndsAndSymmetry) {
  // 0 of n: the lower end is 0 exactly (the clamp), and n of n the upper end 1; the interval of
  // F failures is that of n − F successes mirrored, to rounding.
  for (std::size_t n : {1u, 2u, 7u, 100u, 100000u}) {
    EXPECT_EQ(st::wilson_interval(0, n).low, 0.0) << n;
    EXPECT_EQ(st::wilson_interval(n, n).high, 1.0) << n;
    EXPECT_GT(st::wilson_interval(0, n).high, 0.0) << n;  // never the empty [0, 0] of the Wald interval
    for (std::size_t f : {std::size_t{0}, n / 3, n / 2, n}) {
      const st::Interval a = st::wilson_interval(f, n), b = st::wilson_interval(n - f, n);
      EXPECT_NEAR(a.low, 1.0 - b.high, 1e-15) << f << "/" << n;
      EXPECT_NEAR(a.high, 1.0 - b.low, 1e-15) << f << "/" << n;
      EXPECT_LE(a.low, double(f) / double(n));
      EXPECT_GE(a.high, double(f) / double(n));
    }
  }
  EXPECT_THROW(st::wilson_interval(0, 0), std::invalid_argument);
  EXPECT_THROW(st::wilson_interval(3, 2), std::invalid_argument);
}

namespace {

// The sign test's tail summed apart from the engine: Σ_{i ≤ k} C(m, i) 2⁻ᵐ in long double, from
// t₀ = 2⁻ᵐ by t_{i+1} = t_i (m − i)/(i + 1) (long double's exponent reaches 2⁻¹⁶³⁸²; the ratio's
// rounding grows like i ulps of 1e-19).
double sign_test_by_sum(std::size_t m, std::size_t b) {
  if (m == 0) return 1.0;
  const std::size_t k = std::min(b, m - b);
  long double t = std::ldexp(1.0L, -static_cast<int>(m)), sum = 0;
  for (std::size_t i = 0; i <= k; ++i) {
    sum += t;
    t = t * static_cast<long double>(m - i) / static_cast<long double>(i + 1);
  }
  return static_cast<double>(std::min(1.0L, 2 * sum));
}

}  // namespace

TEST(StatsSignTest, AnalyticTailsAndTheSumForAnyM) {
  EXPECT_EQ(st::sign_test_p(0, 0), 1.0);  // no untied pair: nothing to test
  // b = 0 and b = 1: p = 2·2⁻ᵐ and 2(1 + m)2⁻ᵐ, also far past m ≈ 1030, where the plain sum in
  // doubles overflows C(m, i).
  for (std::size_t m : {1u, 2u, 10u, 100u, 1000u, 1020u}) {
    const double two = std::ldexp(1.0, 1 - static_cast<int>(m));
    EXPECT_NEAR(st::sign_test_p(m, 0), std::min(1.0, two), 1e-13 * two) << m;
    EXPECT_NEAR(st::sign_test_p(m, m), std::min(1.0, two), 1e-13 * two) << m;  // two-sided: symmetric
    if (m >= 3) {
      const double one = two * static_cast<double>(1 + m);
      EXPECT_NEAR(st::sign_test_p(m, 1), one, 1e-12 * one) << m;
    }
  }
  // m = 10, b = 2: 2 (1 + 10 + 45)/1024 = 0.109375 exactly; b = 5: p = 1 (capped).
  EXPECT_DOUBLE_EQ(st::sign_test_p(10, 2), 0.109375);
  EXPECT_EQ(st::sign_test_p(10, 5), 1.0);
  // Against the sum in long double, to 1e-12 relative, up to m = 16000 and deep in the tail.
  for (std::size_t m : {7u, 50u, 1029u, 1031u, 2000u, 5001u, 16000u})
    for (double share : {0.0, 0.01, 0.3, 0.45, 0.49, 0.5, 0.7, 1.0}) {
      const auto b = static_cast<std::size_t>(share * static_cast<double>(m));
      const double expected = sign_test_by_sum(m, b);
      if (expected < 1e-300) continue;  // below doubles' normal range: both are 0 or subnormal
      EXPECT_NEAR(st::sign_test_p(m, b), expected, 1e-12 * expected) << "m " << m << " b " << b;
    }
  EXPECT_THROW(st::sign_test_p(3, 4), std::invalid_argument);
}

TEST(StatsSignTest, AgreesWithSciPysBinomtest) {
  if (std::system("/usr/bin/python3 -c 'import scipy.stats' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 cannot import scipy (scripts/install-deps.sh installs python3-scipy)";
  const std::vector<std::pair<std::size_t, std::size_t>> cases = {
      {1, 0}, {9, 2}, {20, 6}, {100, 38}, {100, 62}, {1000, 460}, {1500, 700}, {5000, 2400}, {100000, 49500}, {300000, 150600}};
  const std::string dir = scratch_dir();
  {
    std::ofstream in(dir + "/binom.txt");
    for (const auto& [m, b] : cases) in << m << ' ' << b << '\n';
    std::ofstream script(dir + "/binom.py");
    script << "import sys\nfrom scipy.stats import binomtest\n"
              "out = open(sys.argv[2], 'w')\n"
              "for line in open(sys.argv[1]):\n"
              "    m, b = map(int, line.split())\n"
              "    out.write('%r\\n' % float(binomtest(b, m, 0.5, alternative='two-sided').pvalue))\n";
  }
  const std::string cmd = "/usr/bin/python3 " + dir + "/binom.py " + dir + "/binom.txt " + dir + "/binom_out.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream out(dir + "/binom_out.txt");
  for (const auto& [m, b] : cases) {
    std::string text;
    ASSERT_TRUE(out >> text) << m;
    const double p = std::strtod(text.c_str(), nullptr);
    // SciPy sums its pmf terms (each from its own betaln); 1e-10 covers their roundings.
    EXPECT_NEAR(st::sign_test_p(m, b), p, 1e-10 * p) << "m " << m << " b " << b;
  }
  std::filesystem::remove_all(dir);
}
