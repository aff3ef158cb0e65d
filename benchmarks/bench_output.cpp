// series.csv's numbers: io::write_shortest against fmt::format_to(p, "{}", v), the writer it
// replaced (same bytes, tests/test_shortest.cpp), on the numbers of a paper run's series.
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

template <class Write>
void format_all(benchmark::State& state, Write write) {
  const std::vector<double>& xs = series_numbers();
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

void BM_SeriesNumbers_fmt(benchmark::State& state) {
  format_all(state, [](char* p, double x) { return fmt::format_to(p, "{}", x); });
}
void BM_SeriesNumbers_write_shortest(benchmark::State& state) {
  format_all(state, [](char* p, double x) { return io::write_shortest(p, x); });
}
BENCHMARK(BM_SeriesNumbers_fmt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeriesNumbers_write_shortest)->Unit(benchmark::kMillisecond);

}  // namespace
