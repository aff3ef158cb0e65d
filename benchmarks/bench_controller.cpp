// The controller step: kinematic block + adaptive deformation + approximate model, for each
// model × adaptation, on inputs recorded from a paper run.
#include <benchmark/benchmark.h>

#include "bench_inputs.hpp"
#include <sgfpt/controller.hpp>

namespace {

using namespace sgfpt;

enum class Adapt { none, sgfpt, sgfpt_tuner, rfpt };

void BM_ControllerStep(benchmark::State& state, ModelKind model, Adapt adapt) {
  ExperimentConfig c = bench::paper_config("fully_soft_adaptive");
  c.controller.model.kind = model;
  AdaptationConfig& a = c.controller.adaptation;
  a.kind = adapt == Adapt::none ? AdaptationKind::none
           : adapt == Adapt::rfpt ? AdaptationKind::rfpt : AdaptationKind::sgfpt;
  if (adapt == Adapt::rfpt) a.rfpt_A = 1e-5;
  if (adapt != Adapt::sgfpt_tuner) a.tuner.kind = TunerKind::none;
  Controller controller(c);
  const NominalTrajectory<2> nominal(c.trajectory);
  const auto& in = bench::recorded_inputs();
  // Nominal samples are precomputed: the trajectory is not part of the controller step.
  std::vector<NominalSample<2>> nom;
  for (const FptRow<2>& r : in.rows) nom.push_back(nominal.at(r.t));
  long k = 1;
  for (auto _ : state) {
    const FptRow<2>& r = in[static_cast<size_t>(k)];
    ControlOutput<2> u = controller.step(k, nom[static_cast<size_t>(k) & 1023], r.x.head<2>(),
                                      r.x.tail<2>(), r.response);
    benchmark::DoNotOptimize(u);
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}

#define SGFPT_CONTROLLER_BENCH(model, adapt) \
  BENCHMARK_CAPTURE(BM_ControllerStep, model##_##adapt, ModelKind::model, Adapt::adapt)

SGFPT_CONTROLLER_BENCH(affine, none);
SGFPT_CONTROLLER_BENCH(affine, sgfpt);
SGFPT_CONTROLLER_BENCH(affine, sgfpt_tuner);
SGFPT_CONTROLLER_BENCH(affine, rfpt);
SGFPT_CONTROLLER_BENCH(soft, none);
SGFPT_CONTROLLER_BENCH(soft, sgfpt);
SGFPT_CONTROLLER_BENCH(soft, sgfpt_tuner);
SGFPT_CONTROLLER_BENCH(soft, rfpt);
SGFPT_CONTROLLER_BENCH(fully_soft, none);
SGFPT_CONTROLLER_BENCH(fully_soft, sgfpt);
SGFPT_CONTROLLER_BENCH(fully_soft, sgfpt_tuner);
SGFPT_CONTROLLER_BENCH(fully_soft, rfpt);

}  // namespace
