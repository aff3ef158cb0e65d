// The baseline laws slotine_li and sliding_mode (docs/model.md §15): their equations recomputed
// here from the docs' formulas, their closed-loop properties and their columns (their
// descriptors: test_laws_descriptor.cpp).
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/law/sliding_mode.hpp>

#include "law_test_util.hpp"

using namespace law_test;

TEST(Laws, SlotineLiColumnsAreThoseOfTheDocs) {
  const Outcome o = run(pendulum_with({{"law", "slotine_li"}, {"gamma", {1.0, 1.0}}}));
  const std::vector<std::string> expected = {
      "t", "q1", "q2", "dq1", "dq2", "q1_nom", "q2_nom", "ddq1_ref", "ddq2_ref", "s1", "s2",
      "ddq1_real", "ddq2_real", "Q1", "Q2", "theta1", "theta2"};
  EXPECT_EQ(o.table.header, expected);
  const Outcome m = run(pendulum_with({{"law", "sliding_mode"}}));
  const std::vector<std::string> sliding(expected.begin(), expected.end() - 2);
  EXPECT_EQ(m.table.header, sliding);
}

TEST(Laws, SlotineLiTorqueAndUpdateFollowEquations15_2And15_3) {
  // Every row recomputed from the docs' formulas (15.1)–(15.3) and the pendulum's Y (14.2).
  const double lambda = 7.0, T = 1e-3, KD[2] = {30.0, 20.0}, G[2] = {0.5, 2.0};
  const Outcome o = run(pendulum_with({{"law", "slotine_li"}, {"lambda", lambda},
                                       {"KD", {KD[0], KD[1]}}, {"gamma", {G[0], G[1]}}}));
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  const Table& tb = o.table;
  ASSERT_EQ(tb.rows.size(), 4000u);
  EXPECT_EQ(tb.at(0, "theta1"), 1.0);  // θ of the analytic model m̂ L̂² = 1, m̂ ĝ L̂ = 10
  EXPECT_EQ(tb.at(0, "theta2"), 10.0);
  for (std::size_t i = 0; i + 1 < tb.rows.size(); i += 37) {
    const Nominal n(tb.at(i, "t"));
    const double q1 = tb.at(i, "q1"), dq1 = tb.at(i, "dq1"), dq2 = tb.at(i, "dq2");
    const double q[2] = {q1, tb.at(i, "q2")}, dq[2] = {dq1, dq2};
    double dqr[2], ddqr[2], s[2];
    for (int j = 0; j < 2; ++j) {
      dqr[j] = n.dq[j] + lambda * (n.q[j] - q[j]);
      ddqr[j] = n.ddq[j] + lambda * (n.dq[j] - dq[j]);
      s[j] = dq[j] - dqr[j];
    }
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    const double Y[2][2] = {{ddqr[0] - s1 * c1 * dq2 * dqr[1], s1},
                            {s1 * s1 * ddqr[1] + s1 * c1 * (dq2 * dqr[0] + dq1 * dqr[1]), 0.0}};
    const double th[2] = {tb.at(i, "theta1"), tb.at(i, "theta2")};
    for (int r = 0; r < 2; ++r) {
      const double Q = Y[r][0] * th[0] + Y[r][1] * th[1] - KD[r] * s[r];
      EXPECT_NEAR(tb.at(i, "Q" + std::to_string(r + 1)), Q, 1e-9 * (1.0 + std::abs(Q)));
      EXPECT_NEAR(tb.at(i, "s" + std::to_string(r + 1)), s[r], 1e-12);
      EXPECT_NEAR(tb.at(i, "ddq" + std::to_string(r + 1) + "_ref"), ddqr[r], 1e-9);
    }
    for (int c = 0; c < 2; ++c) {
      const double next = th[c] - T * G[c] * (Y[0][c] * s[0] + Y[1][c] * s[1]);
      EXPECT_NEAR(tb.at(i + 1, "theta" + std::to_string(c + 1)), next, 1e-9 * (1.0 + std::abs(next)));
    }
  }
}

TEST(Laws, SlidingModeTorqueFollowsEquations15_4And15_5) {
  // The analytic pendulum model m̂, L̂, ĝ = 1, 1, 10 written out (1.1)–(1.2).
  const double lambda = 5.0, K[2] = {3.0, 4.0}, phi = 0.1;
  const Outcome o = run(pendulum_with({{"law", "sliding_mode"}, {"lambda", lambda},
                                       {"K", {K[0], K[1]}}, {"phi", phi}}));
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  const Table& tb = o.table;
  int saturated = 0;
  for (std::size_t i = 0; i < tb.rows.size(); i += 23) {
    const Nominal n(tb.at(i, "t"));
    const double q[2] = {tb.at(i, "q1"), tb.at(i, "q2")}, dq[2] = {tb.at(i, "dq1"), tb.at(i, "dq2")};
    double cmd[2];
    for (int j = 0; j < 2; ++j) {
      const double e = n.q[j] - q[j], de = n.dq[j] - dq[j];
      const double s = dq[j] - (n.dq[j] + lambda * e);
      const double x = s / phi;
      if (std::abs(x) > 1.0) ++saturated;
      cmd[j] = n.ddq[j] + lambda * de - K[j] * std::max(-1.0, std::min(1.0, x));
    }
    const double sn = std::sin(q[0]), cs = std::cos(q[0]);
    const double Q1 = cmd[0] - sn * cs * dq[1] * dq[1] + 10.0 * sn;
    const double Q2 = sn * sn * cmd[1] + 2.0 * sn * cs * dq[0] * dq[1];
    EXPECT_NEAR(tb.at(i, "Q1"), Q1, 1e-9 * (1.0 + std::abs(Q1)));
    EXPECT_NEAR(tb.at(i, "Q2"), Q2, 1e-9 * (1.0 + std::abs(Q2)));
  }
  EXPECT_GT(saturated, 0);  // the run starts outside the layer: the saturated branch is covered
}

TEST(Laws, SlidingModeWithTheExactModelStaysInItsBoundaryLayer) {
  // Exact model, no disturbance: after the reaching phase |s| ≤ φ, hence |e| ≲ φ/Λ (§15.2).
  const double lambda = 20.0, phi = 0.05;
  json j = pendulum_with({{"law", "sliding_mode"}, {"lambda", lambda}, {"phi", phi}});
  j["controller"]["model"] = {{"kind", "exact"}};
  j["initial_state"]["qdot"] = {0.6, -0.4};  // |s| ≈ 0.6 > φ at t = 0
  const Outcome o = run(j);
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  const Table& tb = o.table;
  EXPECT_GT(std::abs(tb.at(0, "s1")), phi);
  double reached = -1.0;
  for (std::size_t i = 0; i < tb.rows.size() && reached < 0; ++i)
    if (std::abs(tb.at(i, "s1")) <= phi && std::abs(tb.at(i, "s2")) <= phi) reached = tb.at(i, "t");
  // K = 10 drives |s| down at least at 10 per second: 0.6 takes at most 0.06 s (plus the layer).
  ASSERT_GE(reached, 0.0);
  EXPECT_LT(reached, 0.2);
  double max_s = 0.0, max_e = 0.0;
  for (std::size_t i = 0; i < tb.rows.size(); ++i) {
    if (tb.at(i, "t") < reached) continue;
    for (int k = 1; k <= 2; ++k) {
      const std::string n = std::to_string(k);
      max_s = std::max(max_s, std::abs(tb.at(i, "s" + n)));
      if (tb.at(i, "t") >= reached + 5.0 / lambda)  // e follows ė = −Λ e + … within a few 1/Λ
        max_e = std::max(max_e, std::abs(tb.at(i, "q" + n + "_nom") - tb.at(i, "q" + n)));
    }
  }
  EXPECT_LE(max_s, phi);
  EXPECT_LE(max_e, phi / lambda);
}

namespace {

// V = ½ sᵀ H s + ½ θ̃ᵀ Γ⁻¹ θ̃ along a pendulum run (H of eq. 1.1, true θ = (m L², m g L)).
std::vector<double> lyapunov(const Outcome& o, const double gamma[2]) {
  const double m = 0.5, L = 1.5, g = 9.81, theta[2] = {m * L * L, m * g * L};
  std::vector<double> V;
  for (std::size_t i = 0; i < o.table.rows.size(); ++i) {
    const double s1 = o.table.at(i, "s1"), s2 = o.table.at(i, "s2");
    const double sn = std::sin(o.table.at(i, "q1"));
    const double H11 = m * L * L, H22 = m * L * L * sn * sn;
    double v = 0.5 * (H11 * s1 * s1 + H22 * s2 * s2);
    for (int c = 0; c < 2; ++c) {
      const double d = o.table.at(i, "theta" + std::to_string(c + 1)) - theta[c];
      v += 0.5 * d * d / gamma[c];
    }
    V.push_back(v);
  }
  return V;
}

}  // namespace

namespace {

Outcome slotine_li_run(double T, double KD, const double gamma[2]) {
  json j = pendulum_with({{"law", "slotine_li"}, {"KD", {KD, KD}}, {"lambda", 5.0},
                          {"gamma", {gamma[0], gamma[1]}}});
  j["controller"]["period"] = T;
  j["integrator"] = {{"kind", "rk4"}, {"step", T / 4}};
  return run(j);
}

}  // namespace

TEST(Laws, SlotineLiDrivesItsLyapunovFunctionDown) {
  // Continuous time: dV/dt = −sᵀ KD s ≤ 0 (§15.1). Sampled at T = 2 ms with the zero-order hold,
  // V must still fall: no rise above 1e-9 V(0) from one cycle to the next, and by 40 % overall
  // (θ̃ need not vanish, so V need not reach 0).
  const double gamma[2] = {2.0, 5.0};
  for (const double KD : {2.0, 5.0, 60.0}) {
    const Outcome o = slotine_li_run(2e-3, KD, gamma);
    ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
    const std::vector<double> V = lyapunov(o, gamma);
    double rise = 0.0;
    for (std::size_t i = 1; i < V.size(); ++i) rise = std::max(rise, V[i] - V[i - 1]);
    EXPECT_LE(rise, 1e-9 * V.front()) << "KD = " << KD;
    EXPECT_LT(V.back(), 0.6 * V.front()) << "KD = " << KD;
  }
}

TEST(Laws, SlotineLiWithoutDampingConservesVUpToADriftThatShrinksWithT) {
  // KD = 0: dV/dt = 0 in continuous time; the sampled law moves V by an amount of order T.
  const double gamma[2] = {2.0, 5.0};
  double drift[3] = {};
  const double periods[3] = {4e-3, 1e-3, 2.5e-4};
  for (int i = 0; i < 3; ++i) {
    const Outcome o = slotine_li_run(periods[i], 0.0, gamma);
    ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
    const std::vector<double> V = lyapunov(o, gamma);
    for (double v : V) drift[i] = std::max(drift[i], std::abs(v - V.front()) / V.front());
    std::printf("T = %g: largest |V - V(0)| / V(0) = %g\n", periods[i], drift[i]);
  }
  EXPECT_LT(drift[0], 0.2);
  EXPECT_LT(drift[1], 0.5 * drift[0]);
  EXPECT_LT(drift[2], 0.5 * drift[1]);
}

TEST(Laws, AConfigBuiltInCodeWithoutTheLawsParametersIsAnError) {
  // Not a crash: the laws' constructors check what they are given (the reader always gives it).
  ExperimentConfig c = io::parse_descriptor(pendulum_with({{"law", "slotine_li"}, {"gamma", {1.0, 1.0}}}));
  c.controller.law = "sliding_mode";  // slotine_li's parameters under another law
  EXPECT_THROW(Simulation{c}, std::invalid_argument);
  c.controller.law_params = AnyParams{};
  EXPECT_THROW(Simulation{c}, std::invalid_argument);
  c = io::parse_descriptor(pendulum_with({{"law", "sliding_mode"}}));
  c.controller.law_params.get<SlidingModeParams>()->K = {1.0};  // one gain for two joints
  EXPECT_THROW(Simulation{c}, std::invalid_argument);
  c.controller.law_params.get<SlidingModeParams>()->K = {1.0, 2.0};
  EXPECT_NO_THROW(Simulation{c});
}
