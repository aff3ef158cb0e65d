// The named explicit Butcher tables of the installed SUNDIALS: metadata, and each table's
// convergence order in fixed-step mode (slope of log error over a step ladder ≈ q).
#include <gtest/gtest.h>

#include <arkode/arkode_butcher_erk.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <sgfpt/integrators/arkode.hpp>
#include <sgfpt/integrators/convergence_order.hpp>
#include <sgfpt/integrators/sundials_support.hpp>
#include "test_problems.hpp"

namespace {

using sgfpt::ArkodeIntegrator;
using sgfpt::test::KnownSolution;

// Trailing "_s_p_q" or "_s_q" of a table name: stages, embedding order, order.
std::vector<int> name_numbers(const std::string& name) {
  std::vector<int> numbers;
  std::size_t end = name.size();
  while (end > 0) {
    std::size_t begin = name.rfind('_', end - 1);
    if (begin == std::string::npos) break;
    const std::string token = name.substr(begin + 1, end - begin - 1);
    if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos) break;
    numbers.insert(numbers.begin(), std::stoi(token));
    end = begin;
  }
  return numbers;
}

TEST(ErkTables, NamesAreTheInstalledTablesWithTheirOrders) {
  const auto& names = sgfpt::erk_table_names();
  ASSERT_EQ(names.size(), static_cast<std::size_t>(ARKODE_MAX_ERK_NUM - ARKODE_MIN_ERK_NUM + 1));
  for (int id = ARKODE_MIN_ERK_NUM; id <= ARKODE_MAX_ERK_NUM; ++id) {
    const std::string& name = names[static_cast<std::size_t>(id - ARKODE_MIN_ERK_NUM)];
    SCOPED_TRACE(name);
    EXPECT_TRUE(sgfpt::is_erk_table_name(name));
    // The name loads the same table as the enum value at its position.
    sgfpt::integrators::detail::ButcherTable by_id(
        ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(id)));
    ASSERT_NE(by_id, nullptr);
    const auto info = sgfpt::erk_table_info(name);
    EXPECT_EQ(info.stages, by_id->stages);
    EXPECT_EQ(info.order, by_id->q);
    // The name's own numbers: NAME_s_p_q (embedded) or NAME_s_q (no embedding).
    const auto numbers = name_numbers(name);
    ASSERT_GE(numbers.size(), 2u);
    EXPECT_EQ(info.stages, numbers.front());
    EXPECT_EQ(info.order, numbers.back());
    EXPECT_EQ(info.embedding_order, numbers.size() == 3 ? numbers[1] : 0);
  }
  EXPECT_FALSE(sgfpt::is_erk_table_name("DORMAND_PRINCE_7_4_5"));
  EXPECT_THROW(sgfpt::erk_table_info("ARKODE_NO_SUCH_TABLE"), std::invalid_argument);
}

// Error at t = kEnd with fixed step h = kEnd / steps.
constexpr double kEnd = 2.0;
double fixed_step_error(const std::string& table, int steps) {
  KnownSolution system;
  ArkodeIntegrator::Settings s;
  s.table = table;
  s.fixed_step = kEnd / steps;
  s.max_steps = steps + 10;
  ArkodeIntegrator arkode(system, s);
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0);
  arkode.reset(0.0, y.data());
  const auto status = arkode.advance_to(kEnd, y.data());
  EXPECT_TRUE(status.ok()) << status.message;
  EXPECT_NEAR(static_cast<double>(arkode.steps()), steps, 1.0);  // + at most one tiny last step
  return KnownSolution::error(kEnd, y.data());
}

class ErkOrder : public ::testing::TestWithParam<std::string> {};

TEST_P(ErkOrder, FixedStepLadderShowsTheTableOrder) {
  const std::string table = GetParam();
  const int q = sgfpt::erk_table_info(table).order;
  // Double the number of steps until the error is below 1e-6 (asymptotic regime), then refine
  // the step by factors of 1.25 for up to five more points, stopping before round-off
  // (1e-12) distorts the error. (Needed by the 8th-order table, whose window between the
  // pre-asymptotic regime and round-off is narrow in double precision.)
  int n0 = 1;
  while (fixed_step_error(table, n0) > 1e-6) n0 *= 2;
  std::vector<double> h, e;
  for (int k = 0; k < 6; ++k) {
    const int steps = static_cast<int>(std::lround(n0 * std::pow(1.25, k)));
    const double err = fixed_step_error(table, steps);
    if (err < 1e-12) break;
    h.push_back(kEnd / steps);
    e.push_back(err);
  }
  ASSERT_GE(h.size(), 3u) << "ladder too short above round-off";
  const double slope = sgfpt::log_log_slope(h, e).value_or(NAN);
  std::printf("%-30s q = %d  fitted order %.3f  (errors %.2e .. %.2e)\n", table.c_str(), q,
              slope, e.front(), e.back());
  EXPECT_NEAR(slope, q, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Sundials, ErkOrder, ::testing::ValuesIn(sgfpt::erk_table_names()),
                         [](const auto& param_info) { return param_info.param.substr(7); });

// y_{n+1} = y_n + h Σ b_i k_i, k_i = f(t_n + c_i h, y_n + h Σ_j a_ij k_j), written out here
// from the table's coefficients: what any correct ERK implementation computes.
std::array<double, KnownSolution::n> textbook_rk(ARKodeButcherTable b, double h, int steps) {
  KnownSolution system;
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0), stage{};
  std::vector<std::array<double, KnownSolution::n>> k(static_cast<std::size_t>(b->stages));
  for (int n = 0; n < steps; ++n) {
    const double t = n * h;
    for (int i = 0; i < b->stages; ++i) {
      stage = y;
      for (int j = 0; j < i; ++j)
        for (int m = 0; m < KnownSolution::n; ++m)
          stage[m] += h * b->A[i][j] * k[static_cast<std::size_t>(j)][m];
      system.rhs(t + b->c[i] * h, stage.data(), k[static_cast<std::size_t>(i)].data());
    }
    for (int i = 0; i < b->stages; ++i)
      for (int m = 0; m < KnownSolution::n; ++m)
        y[m] += h * b->b[i] * k[static_cast<std::size_t>(i)][m];
  }
  return y;
}

// Every table, fixed step, agrees with the textbook evaluation of its own coefficients —
// including those SUNDIALS 6.4's ERKStep gets wrong (see ErkTableInfo::mishandled_by_erkstep).
TEST_P(ErkOrder, FixedStepMatchesTextbookRungeKuttaOfTheTable) {
  const std::string table = GetParam();
  sgfpt::integrators::detail::ButcherTable b(ARKodeButcherTable_LoadERKByName(table.c_str()));
  ASSERT_NE(b, nullptr);
  constexpr int steps = 20;
  const double h = 0.1;
  KnownSolution system;
  ArkodeIntegrator::Settings s;
  s.table = table;
  s.fixed_step = h;
  ArkodeIntegrator arkode(system, s);
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0);
  arkode.reset(0.0, y.data());
  ASSERT_TRUE(arkode.advance_to(steps * h, y.data()).ok());
  const auto expected = textbook_rk(b.get(), h, steps);
  for (int m = 0; m < KnownSolution::n; ++m) EXPECT_NEAR(y[m], expected[m], 1e-13) << m;
  EXPECT_EQ(arkode.steps(), steps);
}

// Fixed step inside the zero-order-hold pattern: the table and the step survive every
// ERKStepReInit, and T = 10 h takes exactly 10 steps per cycle.
TEST(ErkFixedStep, ZeroOrderHoldCyclesKeepTableAndStep) {
  KnownSolution system;
  ArkodeIntegrator::Settings s;
  s.table = "ARKODE_ZONNEVELD_5_3_4";
  s.fixed_step = 1e-4;
  s.max_steps = 2000;
  ArkodeIntegrator cycled(system, s);
  ArkodeIntegrator straight(system, s);
  EXPECT_EQ(cycled.order(), 4);
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0), z = y;
  cycled.reset(0.0, y.data());
  for (int k = 1; k <= 100; ++k) {
    cycled.reset(cycled.time(), y.data());
    const auto status = cycled.advance_to(k * 1e-3, y.data());
    ASSERT_TRUE(status.ok()) << "cycle " << k << ": " << status.message;
  }
  EXPECT_EQ(cycled.steps(), 1000);
  straight.reset(0.0, z.data());
  ASSERT_TRUE(straight.advance_to(0.1, z.data()).ok());
  for (int i = 0; i < KnownSolution::n; ++i) EXPECT_NEAR(y[i], z[i], 1e-13);
  std::printf("100 cycles x 10 steps: %ld steps, %ld rhs evaluations (5 stages)\n",
              cycled.steps(), cycled.rhs_evaluations());
}

}  // namespace
