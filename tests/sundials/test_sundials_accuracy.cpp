// Adaptive SUNDIALS integrators meet their tolerance against a known solution, driven both
// in one stretch and in the zero-order-hold pattern (reset at every control instant).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include <sgfpt/integrators/arkode.hpp>
#include <sgfpt/integrators/cvode.hpp>
#include "test_problems.hpp"

namespace {

using sgfpt::ArkodeIntegrator;
using sgfpt::CvodeIntegrator;
using sgfpt::test::KnownSolution;

constexpr double kEnd = 10.0;
constexpr double kPeriod = 0.1;  // "control period" of the zero-order-hold runs
// SUNDIALS controls the local error per step; the global error after 10 time units (and, in
// the zero-order-hold runs, 100 restarts) may exceed the tolerance by this factor.
constexpr double kGlobalFactor = 200.0;

// Worst weighted error over the control instants, integrating period by period with a
// reset at each instant (zoh) or continuing (not zoh).
template <class Integrator>
double worst_weighted_error(Integrator& integrator, bool zoh, double rtol, double atol) {
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0);
  integrator.reset(0.0, y.data());
  double worst = 0.0;
  const int cycles = static_cast<int>(kEnd / kPeriod + 0.5);
  for (int k = 1; k <= cycles; ++k) {
    const double t_next = k * kPeriod;
    if (zoh) integrator.reset(integrator.time(), y.data());
    const auto status = integrator.advance_to(t_next, y.data());
    EXPECT_TRUE(status.ok()) << status.message;
    if (!status.ok()) return 1e300;
    EXPECT_EQ(integrator.time(), t_next);
    worst = std::max(worst, KnownSolution::weighted_error(t_next, y.data(), rtol, atol));
  }
  return worst;
}

struct CvodeCase {
  CvodeIntegrator::Settings::Method method;
  double rtol;
  bool zoh;
};

class CvodeTolerance : public ::testing::TestWithParam<CvodeCase> {};

TEST_P(CvodeTolerance, MeetsToleranceOnKnownSolution) {
  const CvodeCase c = GetParam();
  KnownSolution system;
  CvodeIntegrator::Settings s;
  s.method = c.method;
  s.rtol = c.rtol;
  s.atol = {c.rtol};
  s.max_steps = 5000;
  CvodeIntegrator cvode(system, s);
  const double worst = worst_weighted_error(cvode, c.zoh, s.rtol, s.atol[0]);
  RecordProperty("worst_weighted_error", std::to_string(worst));
  std::printf("cvode %s rtol %.0e %s: worst weighted error %.3g, steps %ld, rhs %ld\n",
              c.method == CvodeIntegrator::Settings::Method::adams ? "adams" : "bdf", c.rtol,
              c.zoh ? "zoh" : "continuous", worst, cvode.steps(), cvode.rhs_evaluations());
  EXPECT_LE(worst, kGlobalFactor);
  EXPECT_GT(cvode.steps(), 0);
  EXPECT_GE(cvode.rhs_evaluations(), cvode.steps());
}

using M = CvodeIntegrator::Settings::Method;
INSTANTIATE_TEST_SUITE_P(
    Sundials, CvodeTolerance,
    ::testing::Values(CvodeCase{M::adams, 1e-6, false}, CvodeCase{M::adams, 1e-8, false},
                      CvodeCase{M::adams, 1e-10, false}, CvodeCase{M::adams, 1e-8, true},
                      CvodeCase{M::bdf, 1e-6, false}, CvodeCase{M::bdf, 1e-8, false},
                      CvodeCase{M::bdf, 1e-10, false}, CvodeCase{M::bdf, 1e-8, true}),
    [](const auto& param_info) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s_%.0e_%s",
                    param_info.param.method == M::adams ? "adams" : "bdf", param_info.param.rtol,
                    param_info.param.zoh ? "zoh" : "cont");
      std::string name = buf;
      for (char& ch : name)
        if (ch == '-' || ch == '+') ch = 'm';
      return name;
    });

struct ArkodeCase {
  std::string table;
  double rtol;
  bool zoh;
};

class ArkodeTolerance : public ::testing::TestWithParam<ArkodeCase> {};

TEST_P(ArkodeTolerance, MeetsToleranceOnKnownSolution) {
  const ArkodeCase c = GetParam();
  KnownSolution system;
  ArkodeIntegrator::Settings s;
  s.table = c.table;
  s.rtol = c.rtol;
  s.atol = {c.rtol};
  s.max_steps = 100000;
  ArkodeIntegrator arkode(system, s);
  const double worst = worst_weighted_error(arkode, c.zoh, s.rtol, s.atol[0]);
  std::printf("arkode %s rtol %.0e %s: worst weighted error %.3g, steps %ld, rhs %ld\n",
              c.table.c_str(), c.rtol, c.zoh ? "zoh" : "continuous", worst, arkode.steps(),
              arkode.rhs_evaluations());
  EXPECT_LE(worst, kGlobalFactor);
}

std::vector<ArkodeCase> arkode_cases() {
  std::vector<ArkodeCase> cases;
  for (const auto& name : sgfpt::erk_table_names()) {
    if (sgfpt::erk_table_info(name).embedding_order == 0) continue;  // fixed step only
    for (double rtol : {1e-6, 1e-9}) cases.push_back({name, rtol, false});
    cases.push_back({name, 1e-8, true});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Sundials, ArkodeTolerance, ::testing::ValuesIn(arkode_cases()),
                         [](const auto& param_info) {
                           char buf[32];
                           std::snprintf(buf, sizeof buf, "_%.0e_%s", param_info.param.rtol,
                                         param_info.param.zoh ? "zoh" : "cont");
                           std::string name = param_info.param.table.substr(7) + buf;
                           for (char& ch : name)
                             if (ch == '-' || ch == '+') ch = 'm';
                           return name;
                         });

}  // namespace
