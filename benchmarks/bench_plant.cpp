// The plant's acceleration and one control cycle (10 substeps) of each fixed-step integrator.
#include <benchmark/benchmark.h>

#include "bench_inputs.hpp"
#include <sgfpt/integrators/euler.hpp>
#include <sgfpt/integrators/rk4.hpp>
#include <sgfpt/integrators/semi_implicit_euler.hpp>
#include <sgfpt/plant/pendulum.hpp>

namespace {

using namespace sgfpt;

void BM_PlantAcceleration(benchmark::State& state) {
  const auto& in = bench::recorded_inputs();
  const PlantParams p{};
  size_t i = 0;
  bool singular = false;
  for (auto _ : state) {
    const FptRow<2>& r = in[i++];
    Vec2 a = pendulum_acceleration(p, r.x[0], r.x[2], r.x[3], r.control.Q, singular);
    benchmark::DoNotOptimize(a);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantAcceleration);

template <class Integrator>
void BM_ControlCycleIntegration(benchmark::State& state) {
  const auto& in = bench::recorded_inputs();
  PendulumRhs f;
  size_t i = 0;
  for (auto _ : state) {
    const FptRow<2>& r = in[i++];
    f.Q = r.control.Q;
    Vec4 x = r.x;
    for (int s = 0; s < 10; ++s) Integrator::step(f, x, 1e-4);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["substeps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 10, benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_ControlCycleIntegration, Euler);
BENCHMARK_TEMPLATE(BM_ControlCycleIntegration, SemiImplicitEuler);
BENCHMARK_TEMPLATE(BM_ControlCycleIntegration, Rk4);

}  // namespace
