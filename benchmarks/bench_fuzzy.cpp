// Our fuzzy approximator against fuzzylite's Engine evaluating the same rule base (9 rules,
// zero-order Takagi–Sugeno, weighted average), the FLL written here from our partition.
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <vector>

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <sgfpt/fuzzy/fuzzy_approximator.hpp>

namespace {

using namespace sgfpt;

// The built-in memberships, by enumerator.
enum class Membership { triangle, gaussian };
MembershipConfig config_of(Membership m) {
  return m == Membership::triangle ? MembershipConfig(MembershipConfig::of<TriangleMembership>())
                                   : MembershipConfig(MembershipConfig::of<GaussianMembership>());
}

FuzzyPartition partition(Membership m) {
  FuzzyPartition p;
  p.membership = config_of(m);
  p.rules = 9;
  p.range = {-std::numbers::pi, std::numbers::pi};
  return p;
}

std::string fll_of(const FuzzyApproximator& mu, Membership m) {
  const auto& c = mu.nodes();
  const double h = c[1] - c[0];
  std::ostringstream o;
  o.precision(17);
  o << "Engine: sine\nInputVariable: x\n  enabled: true\n  range: " << c.front() << " " << c.back()
    << "\n  lock-range: true\n";
  for (size_t i = 0; i < c.size(); ++i) {
    if (m == Membership::triangle)
      o << "  term: t" << i << " Triangle " << c[i] - h << " " << c[i] << " " << c[i] + h << "\n";
    else
      o << "  term: t" << i << " Gaussian " << c[i] << " " << h / 2 << "\n";
  }
  o << "OutputVariable: y\n  enabled: true\n  range: -1 1\n  lock-range: false\n"
       "  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n"
       "  lock-previous: false\n";
  for (size_t i = 0; i < c.size(); ++i) o << "  term: c" << i << " Constant " << mu.consequents()[i] << "\n";
  o << "RuleBlock: rules\n  enabled: true\n  conjunction: none\n  disjunction: none\n"
       "  implication: none\n  activation: General\n";
  for (size_t i = 0; i < c.size(); ++i) o << "  rule: if x is t" << i << " then y is c" << i << "\n";
  return o.str();
}

std::vector<double> inputs() {
  std::vector<double> x(1024);
  for (size_t i = 0; i < x.size(); ++i) x[i] = -3.0 + 6.0 * static_cast<double>((i * 577) % 1024) / 1024.0;
  return x;
}

void BM_FuzzyOurs(benchmark::State& state, Membership m) {
  const FuzzyApproximator mu(partition(m), [](double x) { return std::sin(x); });
  const auto x = inputs();
  size_t i = 0;
  for (auto _ : state) {
    double y = mu(x[i++ & 1023]);
    benchmark::DoNotOptimize(y);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_FuzzyOurs, triangle, Membership::triangle);
BENCHMARK_CAPTURE(BM_FuzzyOurs, gaussian, Membership::gaussian);

void BM_FuzzyFuzzylite(benchmark::State& state, Membership m) {
  const FuzzyApproximator mu(partition(m), [](double x) { return std::sin(x); });
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll_of(mu, m)));
  std::string status;
  if (!engine->isReady(&status)) {
    state.SkipWithError(status.c_str());
    return;
  }
  fl::InputVariable* in = engine->getInputVariable(0);
  fl::OutputVariable* out = engine->getOutputVariable(0);
  const auto x = inputs();
  size_t i = 0;
  double max_diff = 0;
  for (auto _ : state) {
    const double xi = x[i++ & 1023];
    in->setValue(xi);
    engine->process();
    const double y = out->getValue();
    // Use y before DoNotOptimize: Google Benchmark 1.7's "+m,r" constraint may hand a double
    // back clobbered on GCC.
    max_diff = std::max(max_diff, std::fabs(y - mu(xi)));
    benchmark::DoNotOptimize(y);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_diff_vs_ours"] = max_diff;  // the two evaluate the same rule base
}
BENCHMARK_CAPTURE(BM_FuzzyFuzzylite, triangle, Membership::triangle);
BENCHMARK_CAPTURE(BM_FuzzyFuzzylite, gaussian, Membership::gaussian);

}  // namespace
