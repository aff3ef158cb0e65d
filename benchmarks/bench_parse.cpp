// Parsing and validation of a descriptor are linear in its size (issue: bounded input):
// parse_strict + parse_descriptor over a trajectory of N terms, and over N terms that each carry
// an unknown key nested to the depth limit (64 levels; every term is then an issue). And the
// output estimate a suite makes of every run beside parsing it.
#include <string>

#include <benchmark/benchmark.h>

#include "bench_inputs.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/simulation.hpp>

namespace {

using namespace sgfpt;

// A minimal descriptor whose q1 has `n` terms, each followed by `extra` (a JSON member or "").
std::string descriptor_with_terms(long n, const std::string& extra) {
  std::string terms;
  for (long i = 0; i < n; ++i)
    terms += (i ? "," : "") + std::string(R"({"amplitude": 1e-6, "omega": 1.5, "phase": 0.25)") +
             extra + "}";
  return R"({"name": "bench", "duration": 1, "trajectory": {"q1": {"offset": 0.9, "terms": [)" +
         terms + R"(]}, "q2": {}}, "controller": {"model": {"kind": "affine"}}, )"
         R"("integrator": {"kind": "euler"}})";
}

void parse_and_validate(benchmark::State& state, const std::string& text, bool valid) {
  for (auto _ : state) {
    try {
      const nlohmann::json j = io::detail::parse_strict(text);
      const ExperimentConfig c = io::parse_descriptor(j);
      benchmark::DoNotOptimize(c.trajectory[0].terms.data());
      if (!valid) state.SkipWithError("an invalid descriptor was accepted");
    } catch (const io::DescriptorError& e) {
      benchmark::DoNotOptimize(e.issues().data());
      if (valid) state.SkipWithError(e.what());
    }
  }
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<long>(state.iterations()) * static_cast<long>(text.size()));
}

void BM_ParseTrajectoryTerms(benchmark::State& state) {
  parse_and_validate(state, descriptor_with_terms(state.range(0), ""), true);
}
BENCHMARK(BM_ParseTrajectoryTerms)->RangeMultiplier(4)->Range(1 << 8, 1 << 16)
    ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

// Each term's "note" opens 59 more levels: root, trajectory, q1, terms, term = 5, so the deepest
// object is at level 64, the limit.
void BM_ParseNestedTerms(benchmark::State& state) {
  std::string note = ", \"note\": ";
  for (int level = 6; level <= 64; ++level) note += "{\"a\": ";
  note += "0";
  note += std::string(64 - 6 + 1, '}');
  parse_and_validate(state, descriptor_with_terms(state.range(0), note), false);
}
BENCHMARK(BM_ParseNestedTerms)->RangeMultiplier(4)->Range(1 << 5, 1 << 13)
    ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

// What a suite's validation does per run, and what estimating its output adds (sgfpt suite,
// validate: io::estimate_output for every run), on a paper descriptor: parse_descriptor alone,
// then each part of the estimate.
const nlohmann::json& paper_descriptor() {
  static const nlohmann::json j = io::to_json(bench::paper_config("fully_soft_adaptive"));
  return j;
}

void BM_ParsePaperDescriptor(benchmark::State& state) {
  for (auto _ : state) {
    const ExperimentConfig c = io::parse_descriptor(paper_descriptor());
    benchmark::DoNotOptimize(c.name.data());
  }
}
BENCHMARK(BM_ParsePaperDescriptor)->Unit(benchmark::kMicrosecond);

void BM_EstimateOutput(benchmark::State& state) {
  const ExperimentConfig c = io::parse_descriptor(paper_descriptor());
  for (auto _ : state) {
    const io::OutputEstimate o = io::estimate_output(c, io::estimate_work(c));
    benchmark::DoNotOptimize(o.series);
  }
}
BENCHMARK(BM_EstimateOutput)->Unit(benchmark::kMicrosecond);

void BM_EstimateOutputHeader(benchmark::State& state) {
  const ExperimentConfig c = io::parse_descriptor(paper_descriptor());
  for (auto _ : state) benchmark::DoNotOptimize(Simulation(c).header().size());
}
BENCHMARK(BM_EstimateOutputHeader)->Unit(benchmark::kMicrosecond);

void BM_EstimateOutputExperimentJson(benchmark::State& state) {
  const ExperimentConfig c = io::parse_descriptor(paper_descriptor());
  for (auto _ : state) benchmark::DoNotOptimize(io::to_json(c).dump(2).size());
}
BENCHMARK(BM_EstimateOutputExperimentJson)->Unit(benchmark::kMicrosecond);

}  // namespace
