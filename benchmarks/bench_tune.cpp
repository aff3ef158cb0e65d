// Evaluations per second of the comparison's tuning problems (issue 34): each law's block of
// experiments/compare/<plant>.tuning.suite.json — its 8 sampled plants as the scenarios, its
// gains as the tuned parameters — evaluated at its start on one thread, on the scalar engine and
// on the batch engine (the 8 plants share batches). An evaluation runs every scenario (no series,
// no files), so evaluations/s is what bounds a tune's budget; scripts/bench-tune.sh runs this and
// times one whole `sgfpt tune` beside it.
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <sgfpt/batch/batch.hpp>
#include <sgfpt/tune/tune.hpp>

namespace {

using namespace sgfpt;
using nlohmann::ordered_json;

// The tune of one block of a tuning grid: the grid's /plant values as the scenarios, each other
// pointer a parameter over the range of the grid's values (of an array's first entry), searched
// in its logarithm when positive.
tune::TuneSpec problem(const std::string& plant, const std::string& law) {
  const std::string dir = std::string(SGFPT_SOURCE_DIR) + "/experiments/compare";
  std::ifstream in(dir + "/" + plant + ".tuning.suite.json");
  const ordered_json suite = ordered_json::parse(in);
  for (const ordered_json& block : suite["grid"]) {
    if (block["name"] != law) continue;
    ordered_json t = {{"name", plant + "_" + law},
                      {"scenarios", {{"name", "scenarios"},
                                     {"grid", {{{"name", law}, {"base", block["base"]},
                                                {"parameters", {{"/plant", block["parameters"]["/plant"]}}}}}}}},
                      {"parameters", ordered_json::object()},
                      {"objective", {{"metric", "max_abs_error"}}},
                      {"optimizer", {{"kind", "bobyqa"}, {"evaluations", 200}}}};
    t["scenarios"]["grid"][0]["base"]["output"]["format"] = "none";
    for (const auto& [pointer, values] : block["parameters"].items()) {
      if (pointer == "/plant") continue;
      std::vector<double> v;
      for (const ordered_json& x : values) v.push_back(x.is_array() ? x[0].get<double>() : x.get<double>());
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      t["parameters"][pointer] = {{"low", *lo}, {"high", *hi}, {"scale", *lo > 0 ? "log" : "linear"}};
    }
    return tune::tune_from_json(t, dir);
  }
  throw std::invalid_argument("no block " + law);
}

void BM_Evaluation(benchmark::State& state, const char* plant, const char* law, suite::Engine engine) {
  const tune::TuneSpec spec = problem(plant, law);
  std::vector<double> start;
  for (const tune::Parameter& p : spec.parameters) start.push_back(p.start);
  long feasible = 0;
  for (auto _ : state) {
    const tune::Evaluation e = tune::evaluate(spec, start, 1, nullptr, engine);
    feasible += e.feasible;
    benchmark::DoNotOptimize(e.objective);
  }
  if (feasible != static_cast<long>(state.iterations())) state.SkipWithError("an evaluation was infeasible");
  state.counters["evaluations_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["scenarios"] = static_cast<double>(spec.resolved.size());
  if (engine == suite::Engine::batch) {
    const batch::Target& t = batch::best_target();
    state.SetLabel(std::string(t.name) + ", " + std::to_string(t.lanes) + " lanes");
  }
}

#define SGFPT_TUNE_BENCH(plant, law)                                                                          \
  BENCHMARK_CAPTURE(BM_Evaluation, plant##_##law##_scalar, #plant, #law, suite::Engine::scalar)->Unit(benchmark::kMillisecond)->MinTime(2.0); \
  BENCHMARK_CAPTURE(BM_Evaluation, plant##_##law##_batch, #plant, #law, suite::Engine::batch)->Unit(benchmark::kMillisecond)->MinTime(2.0)

SGFPT_TUNE_BENCH(pendulum, fpt_sgfpt);
SGFPT_TUNE_BENCH(pendulum, slotine_li);
SGFPT_TUNE_BENCH(pendulum, sliding_mode);
SGFPT_TUNE_BENCH(arm, fpt_sgfpt);
SGFPT_TUNE_BENCH(arm, slotine_li);
SGFPT_TUNE_BENCH(arm, sliding_mode);

}  // namespace
