// A whole 10 s paper run (the paper's descriptors: 1e4 control cycles, 1e5 Euler substeps) in
// process: without output, and with the series streamed to a file.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "bench_inputs.hpp"
#include <sgfpt/io/run_writer.hpp>

namespace {

using namespace sgfpt;

// Integrator substeps of one run: control cycles x fixed steps per cycle.
double substeps_per_run(const ExperimentConfig& c) {
  return static_cast<double>(control_cycle_count(c.duration, c.controller.period)) *
         static_cast<double>(substeps_per_period(c.controller.period, *fixed_step(c.integrator)));
}

void BM_PaperRun(benchmark::State& state, const char* name) {
  const ExperimentConfig c = bench::paper_config(name);
  if (!is_fixed_step(c.integrator)) {
    state.SkipWithError("the substep rate needs a fixed-step integrator");
    return;
  }
  const double substeps = substeps_per_run(c);
  for (auto _ : state) {
    Simulation sim(c);
    RunSummary s = sim.run(nullptr);
    benchmark::DoNotOptimize(s.final_state);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["substeps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * substeps, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_PaperRun, affine_adaptive, "affine_adaptive")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperRun, soft_adaptive, "soft_adaptive")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperRun, fully_soft_adaptive, "fully_soft_adaptive")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperRun, fully_soft_nonadaptive, "fully_soft_nonadaptive")->Unit(benchmark::kMillisecond);

void BM_PaperRunWithSeries(benchmark::State& state, const char* name) {
  const ExperimentConfig c = bench::paper_config(name);
  const auto file = std::filesystem::temp_directory_path() / "sgfpt_bench_series.csv";
  for (auto _ : state) {
    Simulation sim(c);
    io::CsvSeriesWriter series(file, sim.header());
    RunSummary s = sim.run(&series);
    series.close();
    benchmark::DoNotOptimize(s.final_state);
  }
  std::filesystem::remove(file);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_PaperRunWithSeries, fully_soft_adaptive, "fully_soft_adaptive")->Unit(benchmark::kMillisecond);

}  // namespace
