// The bootstrap interval of the median (docs/statistics.md §3) over n = 10²…10⁵ values, 2000
// resamples as stats.csv and compare.csv take it: O(resamples · n), what a big suite's
// stats.csv and a big `sgfpt compare` spend their time on.
#include <cmath>
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include <sgfpt/stats/counter_rng.hpp>
#include <sgfpt/stats/stats.hpp>

namespace {

// n distinct positive values spread over decades, as a metric's are (a fixed pseudo-random sample).
std::vector<double> sample(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = std::exp(8.0 * sgfpt::stats::unit_interval(sgfpt::stats::counter_bits(7, i, 0, 0)) - 4.0);
  return v;
}

void BM_BootstrapMedianInterval(benchmark::State& state) {
  const std::vector<double> v = sample(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(sgfpt::stats::bootstrap_median_interval(v, 2024));
  state.SetComplexityN(state.range(0));
  state.SetItemsProcessed(static_cast<long>(state.iterations()) * state.range(0) * 2000);  // draws
}
BENCHMARK(BM_BootstrapMedianInterval)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace
