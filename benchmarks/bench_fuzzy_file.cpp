// Loading a fuzzy file is linear in its size (issue 33, M4): the whole load of a descriptor's
// {"file": …} (import, checks, compilation; fuzzy_system_from_text) of the built-in triangle
// partition of sin with N rules as `sgfpt fuzzy export` writes it, FLL and FIS, beside
// fuzzylite's own importer (quadratic: it looks every rule's variable and term up by name in a
// list), measured up to 10⁴ rules only (10⁵ take minutes).
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <sgfpt/fuzzy/membership.hpp>
#include <sgfpt/fuzzy_io/fuzzy_export.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>

namespace {

using namespace sgfpt;
using fuzzy_io::FuzzyFormat;

double sine(double x) { return std::sin(x); }

std::string exported(long rules, FuzzyFormat format) {
  FuzzyPartition p;
  p.membership = MembershipConfig(MembershipConfig::of<TriangleMembership>());
  p.rules = static_cast<int>(rules);
  p.range = {-std::numbers::pi, std::numbers::pi};
  return fuzzy_io::export_fuzzy(p, sine, format, "mu_s", "benchmark");
}

void BM_FuzzyFileLoad(benchmark::State& state, FuzzyFormat format) {
  const std::string text = exported(state.range(0), format);
  for (auto _ : state) {
    const std::shared_ptr<const FuzzySystem> s = fuzzy_io::fuzzy_system_from_text(text, format, "bench");
    if (!s->compiled || s->compiled->rules.size() != static_cast<std::size_t>(state.range(0)))
      state.SkipWithError("the exported partition did not compile");
    benchmark::DoNotOptimize(s.get());
  }
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<long>(state.iterations()) * static_cast<long>(text.size()));
}
BENCHMARK_CAPTURE(BM_FuzzyFileLoad, fll, FuzzyFormat::fll)->RangeMultiplier(10)->Range(100, 100000)
    ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
BENCHMARK_CAPTURE(BM_FuzzyFileLoad, fis, FuzzyFormat::fis)->RangeMultiplier(10)->Range(100, 100000)
    ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

void BM_FuzzyFileFuzzyliteImport(benchmark::State& state, FuzzyFormat format) {
  const std::string text = exported(state.range(0), format);
  fl::fuzzylite::setLogging(false);
  for (auto _ : state) {
    std::unique_ptr<fl::Engine> e(format == FuzzyFormat::fll ? fl::FllImporter().fromString(text)
                                                             : fl::FisImporter().fromString(text));
    benchmark::DoNotOptimize(e.get());
  }
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<long>(state.iterations()) * static_cast<long>(text.size()));
}
BENCHMARK_CAPTURE(BM_FuzzyFileFuzzyliteImport, fll, FuzzyFormat::fll)->RangeMultiplier(10)
    ->Range(100, 10000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNSquared);
BENCHMARK_CAPTURE(BM_FuzzyFileFuzzyliteImport, fis, FuzzyFormat::fis)->RangeMultiplier(10)
    ->Range(100, 10000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNSquared);

}  // namespace
