// series.csv's numbers: io::write_shortest against fmt::format_to(p, "{}", v), the writer it
// replaced (same bytes, tests/test_shortest.cpp), on the numbers of a paper run's series.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench_inputs.hpp"
#include <sgfpt/io/shortest.hpp>

namespace {

using namespace sgfpt;

// Every number of the fully soft adaptive run's series (1e4 rows x 19 columns).
const std::vector<double>& series_numbers() {
  static const std::vector<double> numbers = [] {
    struct Keep final : RowSink {
      std::vector<double> v;
      void row(const Row& r) override {
        v.push_back(r.t);
        v.insert(v.end(), r.values.begin(), r.values.end());
      }
    } keep;
    Simulation sim(bench::paper_config("fully_soft_adaptive"));
    sim.run(&keep);
    return keep.v;
  }();
  return numbers;
}

// 2^16 doubles of a normal(0, 3) distribution: 16-17 significant digits each.
const std::vector<double>& full_length_numbers() {
  static const std::vector<double> numbers = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> normal(0.0, 3.0);
    std::vector<double> v(1 << 16);
    for (double& x : v) x = normal(rng);
    return v;
  }();
  return numbers;
}

template <class Write>
void format_all(benchmark::State& state, const std::vector<double>& xs, Write write) {
  std::vector<char> out(xs.size() * (io::kShortestMaxChars + 1) + io::kShortestBufferBytes);
  for (auto _ : state) {
    char* p = out.data();
    for (double x : xs) {
      p = write(p, x);
      *p++ = ',';
    }
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(xs.size()));
}

char* with_fmt(char* p, double x) { return fmt::format_to(p, "{}", x); }
char* with_write_shortest(char* p, double x) { return io::write_shortest(p, x); }

void BM_SeriesNumbers_fmt(benchmark::State& s) { format_all(s, series_numbers(), with_fmt); }
void BM_SeriesNumbers_write_shortest(benchmark::State& s) { format_all(s, series_numbers(), with_write_shortest); }
void BM_FullLengthNumbers_fmt(benchmark::State& s) { format_all(s, full_length_numbers(), with_fmt); }
void BM_FullLengthNumbers_write_shortest(benchmark::State& s) {
  format_all(s, full_length_numbers(), with_write_shortest);
}
BENCHMARK(BM_SeriesNumbers_fmt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeriesNumbers_write_shortest)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullLengthNumbers_fmt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullLengthNumbers_write_shortest)->Unit(benchmark::kMicrosecond);

}  // namespace
