// The robust fixed-point computation of each sigmoid generator (done once per run).
#include <benchmark/benchmark.h>

#include <sgfpt/sigmoid/fixed_point.hpp>

namespace {

using namespace sgfpt;

void BM_FixedPoint(benchmark::State& state, SigmoidConfig c) {
  const Sigmoid F(c);
  for (auto _ : state) {
    auto p = contractive_fixed_point(F);
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(state.iterations());
}

SigmoidConfig make(SigmoidKind k, Generator g = Generator::tanh) {
  SigmoidConfig c;
  c.kind = k;
  c.g = g;
  if (k == SigmoidKind::atanh_tanh) c.D = 0.3;
  if (k == SigmoidKind::stretched) { c.B = 1.0; c.a = 0.5; c.b = 0.5; c.K = 0.0; }
  if (k == SigmoidKind::tanh_generated || k == SigmoidKind::generated) { c.K = 0.5; c.D = 0.6; }
  if (g == Generator::logistic) { c.K = 0.2; c.D = 0.6; }
  return c;
}

BENCHMARK_CAPTURE(BM_FixedPoint, atanh_tanh, make(SigmoidKind::atanh_tanh))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, tanh_generated, make(SigmoidKind::tanh_generated))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, stretched, make(SigmoidKind::stretched))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, generated_logistic, make(SigmoidKind::generated, Generator::logistic))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, generated_algebraic, make(SigmoidKind::generated, Generator::algebraic))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, generated_atan, make(SigmoidKind::generated, Generator::atan))->Unit(benchmark::kMicrosecond);

}  // namespace
