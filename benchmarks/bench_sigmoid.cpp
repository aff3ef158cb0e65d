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

enum class SigmoidKind { atanh_tanh, tanh_generated, stretched, generated };

SigmoidConfig make(SigmoidKind k, Generator g = Generator::tanh) {
  switch (k) {
    case SigmoidKind::atanh_tanh: return SigmoidConfig::of<AtanhTanh>({.D = 0.3});
    case SigmoidKind::tanh_generated: return SigmoidConfig::of<TanhGenerated>({.K = 0.5, .D = 0.6});
    case SigmoidKind::stretched:
      return SigmoidConfig::of<Stretched>({.B = 1.0, .a = 0.5, .b = 0.5, .K = 0.0});
    case SigmoidKind::generated:
      return SigmoidConfig::of<Generated>({.g = g, .K = g == Generator::logistic ? 0.2 : 0.5, .D = 0.6});
  }
  return {};
}

BENCHMARK_CAPTURE(BM_FixedPoint, atanh_tanh, make(SigmoidKind::atanh_tanh))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, tanh_generated, make(SigmoidKind::tanh_generated))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, stretched, make(SigmoidKind::stretched))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, generated_logistic, make(SigmoidKind::generated, Generator::logistic))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, generated_algebraic, make(SigmoidKind::generated, Generator::algebraic))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FixedPoint, generated_atan, make(SigmoidKind::generated, Generator::atan))->Unit(benchmark::kMicrosecond);

}  // namespace
