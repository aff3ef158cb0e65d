// The batch engine against the scalar engine (issue 20) on one core: every run of
// experiments/sweeps/robustness_mc.suite.json enlarged to 2000 samples per block, series off
// (output.format none), in process (no run directories). Runs per second per core: the
// `runs_per_s` counter; batch over scalar is the ratio of the two benchmarks of a block. The
// block "nonideal" is the adaptive one under the non-ideal loop (a noise study).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <sgfpt/batch/batch.hpp>
#include <sgfpt/simulation.hpp>
#include <sgfpt/suite/suite.hpp>

namespace {

using namespace sgfpt;

constexpr long kSamples = 2000;

// The runs of each block of the enlarged suite, generated once.
const std::map<std::string, std::vector<ExperimentConfig>>& blocks() {
  static const auto runs = [] {
    const std::string file = std::string(SGFPT_SOURCE_DIR) + "/experiments/sweeps/robustness_mc.suite.json";
    std::ifstream in(file);
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    for (auto& block : j["monte_carlo"]) {
      block["samples"] = kSamples;
      block["base"]["output"]["format"] = "none";
    }
    const suite::Suite s = suite::Suite::from_json(j, std::string(SGFPT_SOURCE_DIR) + "/experiments/sweeps");
    std::map<std::string, std::vector<ExperimentConfig>> out;
    for (long i = 0; i < s.size(); ++i) out[s.run(i).block].push_back(s.config(i));
    // A noise study on the adaptive block's plants: each run with its own sensor-noise seed,
    // a disturbance torque (in every Euler substep) and saturated torques.
    std::vector<ExperimentConfig>& nonideal = out["nonideal"];
    for (const ExperimentConfig& c : out.at("adaptive")) {
      ExperimentConfig n = c;
      n.plant.disturbance.resize(2);
      n.plant.disturbance[0].terms = {{0.2, 5.0, 0.0}};
      n.plant.disturbance[1].offset = 0.05;
      n.controller.sensor.seed = static_cast<std::uint64_t>(nonideal.size());
      n.controller.sensor.sigma_q = {1e-4, 1e-4};
      n.controller.sensor.sigma_dq = {1e-3, 1e-3};
      n.controller.actuator.saturation = {12.0, 12.0};
      nonideal.push_back(std::move(n));
    }
    return out;
  }();
  return runs;
}

void BM_Scalar(benchmark::State& state, const char* block) {
  const std::vector<ExperimentConfig>& runs = blocks().at(block);
  long ok = 0;
  for (auto _ : state)
    for (const ExperimentConfig& c : runs) {
      Simulation sim(c);
      ok += sim.run(nullptr).status == RunStatus::ok;
    }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * runs.size()),
                                                    benchmark::Counter::kIsRate);
  state.counters["ok"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
}

void BM_Batch(benchmark::State& state, const char* block) {
  const std::vector<ExperimentConfig>& runs = blocks().at(block);
  const batch::Target& t = batch::best_target();
  std::vector<const ExperimentConfig*> pointers;
  for (const ExperimentConfig& c : runs) pointers.push_back(&c);
  long ok = 0;
  for (auto _ : state)
    for (std::size_t i = 0; i < pointers.size(); i += t.lanes) {
      const std::size_t n = std::min(t.lanes, pointers.size() - i);
      for (const RunSummary& s : batch::run(t, std::span(pointers).subspan(i, n), {})) ok += s.status == RunStatus::ok;
    }
  state.SetLabel(std::string(t.name) + ", " + std::to_string(t.lanes) + " lanes");
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * runs.size()),
                                                    benchmark::Counter::kIsRate);
  state.counters["ok"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
}

// One iteration is a whole block (2000 runs of 10 s): seconds of work already.
BENCHMARK_CAPTURE(BM_Scalar, nonadaptive, "nonadaptive")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Batch, nonadaptive, "nonadaptive")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Scalar, adaptive, "adaptive")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Batch, adaptive, "adaptive")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Scalar, nonideal, "nonideal")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Batch, nonideal, "nonideal")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
