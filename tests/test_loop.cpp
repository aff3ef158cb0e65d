// The non-ideal loop (docs/model.md §17) in process: the noise generator against values worked
// out by hand from eq. 17.3, where each disturbance acts (eq. 17.1: time and step index κ) for
// every integrator, the actuator's limits (eq. 17.4) and the sensors' noise and delay
// (test_loop_validation.cpp: the descriptor's loop keys).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "law_test_util.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/loop/noise.hpp>
#include <sgfpt/simulation.hpp>

using namespace sgfpt;
using nlohmann::json;

namespace {

using law_test::Outcome;
using law_test::run;
using law_test::Table;

// The one-joint duffing plant under a law, Euler 1e-4 at T = 1e-3.
json duffing(const std::string& law = "sliding_mode", double duration = 0.3) {
  json j = json::parse(R"({"name": "loop", "plant": {"kind": "duffing"},
      "trajectory": {"q1": {"terms": [{"amplitude": 0.5, "omega": 1.0}]}},
      "initial_state": {"q": [0.05], "qdot": [0.0]},
      "controller": {"model": {"kind": "exact"}},
      "integrator": {"kind": "euler", "step": 1e-4}})");
  j["duration"] = duration;
  j["controller"]["law"] = law;
  if (law == "fpt") j["controller"]["adaptation"] = {{"kind", "sgfpt"}, {"A", -8.0}};
  return j;
}

// A free unit mass at rest (c = k = k3 = 0): ddq = Q + d exactly.
json free_mass(const std::string& integrator) {
  json j = duffing("sliding_mode", 1.0);
  j["plant"] = {{"kind", "duffing"}, {"m", 1.0}, {"c", 0.0}, {"k", 0.0}, {"k3", 0.0}};
  j["initial_state"] = {{"q", {0.0}}, {"qdot", {0.0}}};
  j["integrator"] = {{"kind", integrator}};
  if (integrator == "euler" || integrator == "semi_implicit_euler" || integrator == "rk4")
    j["integrator"]["step"] = 1e-4;
  return j;
}

const char* const kIntegrators[] = {"euler", "semi_implicit_euler", "rk4", "cvode", "arkode"};

}  // namespace

// Eq. 17.3 worked out by hand with Python integers masked to 64 bits and math.log / math.cos
// (Debian's /usr/bin/python3 tests/data/loop/noise_values.py, written from the docs alone), printed
// with "%.17g". mix(0 + 1·γ) = 0xe220a8397b1dcdaf is SplitMix64's well-known first output for
// seed 0.
TEST(LoopNoise, MatchesValuesWorkedOutFromTheFormula) {
  EXPECT_EQ(splitmix64_output(0, 0), 0xe220a8397b1dcdafULL);
  struct Case {
    std::uint64_t seed;
    long k;
    int channel, n;
    double nu;
  };
  const Case cases[] = {
      {0ULL, 0L, 0, 1, -0.45275774021745807},
      {0ULL, 0L, 1, 1, 2.6506058120796698},
      {0ULL, 0L, 2, 1, -0.98860412462432767},
      {1ULL, 0L, 0, 1, -0.028249746095854695},
      {1ULL, 7L, 2, 2, -0.13915777410060179},
      {9223372036854775807ULL, 0L, 0, 1, 1.7861441101027591},
      {9223372036854775807ULL, 123456789L, 5, 2, -0.462441209080662},
      {42ULL, 1000000000000L, 3, 2, -0.41239673060580789},
      {12345ULL, 1099511627779L, 1, 1, 0.84272091301030339},
      {0ULL, 1L, 0, 3, 0.99331595169005438},
  };
  for (const Case& c : cases)
    EXPECT_EQ(sensor_noise(c.seed, c.k, c.channel, c.n), c.nu) << c.seed << " " << c.k << " " << c.channel;
}

TEST(LoopNoise, IsStandardNormalOverManyDraws) {
  const long N = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (long k = 0; k < N; ++k) {
    const double v = sensor_noise(2026, k / 3, static_cast<int>(k % 3), 1);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / N, var = sum2 / N - mean * mean;
  EXPECT_LT(std::abs(mean), 5.0 / std::sqrt(double(N)));
  EXPECT_LT(std::abs(var - 1.0), 5.0 * std::sqrt(2.0 / double(N)));
}

// A step at t_s = 0.5 (k_s = 500) on a body at rest under zero torque: nothing moves while
// κ < k_s; the end_of_cycle response of cycle k_s − 1 (at t_{k_s}, κ = k_s) has it already.
TEST(LoopDisturbance, StepActsFromItsCycleOnForEveryIntegrator) {
  for (const char* integrator : kIntegrators) {
    SCOPED_TRACE(integrator);
    json j = free_mass(integrator);
    j["plant"]["m"] = 2.0;
    j["plant"]["disturbance"] = json::parse(R"([{"steps": [{"t": 0.5, "value": 0.75}]}])");
    const std::vector<double> zero(1000, 0.0);
    const Outcome o = run(j, zero);
    ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
    ASSERT_EQ(o.table.rows.size(), 1000u);
    for (std::size_t k = 0; k <= 500; ++k) {
      ASSERT_EQ(o.table.at(k, "q1"), 0.0) << k;
      ASSERT_EQ(o.table.at(k, "dq1"), 0.0) << k;
    }
    for (std::size_t k = 0; k + 1 < 500; ++k) ASSERT_EQ(o.table.at(k, "ddq1_real"), 0.0) << k;
    EXPECT_EQ(o.table.at(499, "ddq1_real"), 0.375);  // (0 + 0.75) / 2, κ = k + 1 = 500
    EXPECT_EQ(o.table.at(500, "ddq1_real"), 0.375);
    EXPECT_GT(o.table.at(501, "dq1"), 0.0);
    EXPECT_NEAR(o.table.at(501, "dq1"), 0.375e-3, 1e-10);
    EXPECT_NEAR(o.table.at(999, "dq1"), 0.375 * 0.499, 1e-9);
  }
}

TEST(LoopDisturbance, StartOfCycleResponseUsesTheCyclesOwnIndex) {
  json j = free_mass("euler");
  j["controller"]["law"] = "fpt";  // the responses are the fpt law's
  j["controller"]["response"] = "start_of_cycle";
  j["plant"]["disturbance"] = json::parse(R"([{"steps": [{"t": 0.5, "value": 0.75}]}])");
  const std::vector<double> zero(1000, 0.0);
  const Outcome o = run(j, zero);
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  EXPECT_EQ(o.table.at(499, "ddq1_real"), 0.0);  // at t_k with κ = k
  EXPECT_EQ(o.table.at(500, "ddq1_real"), 0.75);
}

// A constant offset on the free mass (and on duffing with k = k3 = 0 at rest: h = 0): the
// response is d / m exactly, and for the fixed-step methods the velocity is T·d/m per cycle.
TEST(LoopDisturbance, ConstantOffsetGivesDOverMExactly) {
  for (const char* integrator : kIntegrators) {
    SCOPED_TRACE(integrator);
    json j = free_mass(integrator);
    j["plant"]["m"] = 4.0;
    j["plant"]["disturbance"] = json::parse(R"([{"offset": 1.0}])");
    const std::vector<double> zero(100, 0.0);
    const Outcome o = run(j, zero);
    ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
    for (std::size_t k = 0; k < 100; ++k) ASSERT_EQ(o.table.at(k, "ddq1_real"), 0.25) << k;
    EXPECT_NEAR(o.table.at(99, "dq1"), 0.25 * 0.099, 1e-13);
    EXPECT_NEAR(o.table.at(99, "q1"), 0.5 * 0.25 * 0.099 * 0.099, 2e-6);  // Euler: O(h)
  }
}

// A sine d(t) = a sin(ω t + φ) on the free mass: each method's velocity is the quadrature of d
// at its stages' times — Euler and semi-implicit Euler at t_k + i h (recomputed bit for bit),
// RK4 at t_k + i h + {0, h/2, h/2, h} (Simpson per step), CVODE/ARKODE near the exact integral.
TEST(LoopDisturbance, SineIsEvaluatedAtEachStagesTime) {
  const double a = 0.8, w = 7.0, ph = 0.3, h = 1e-4, T = 1e-3;
  const auto d = [&](double t) { return 0.0 + a * std::sin(w * t + ph); };
  for (const char* integrator : kIntegrators) {
    SCOPED_TRACE(integrator);
    json j = free_mass(integrator);
    j["duration"] = 0.2;
    j["plant"]["disturbance"] = {{{"terms", {{{"amplitude", a}, {"omega", w}, {"phase", ph}}}}}};
    const std::vector<double> zero(200, 0.0);
    const Outcome o = run(j, zero);
    ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
    const std::string kind = integrator;
    double dq = 0.0, simpson = 0.0;
    for (std::size_t k = 0; k < 200; ++k) {
      const double t = static_cast<double>(k) * T;
      if (kind == "euler" || kind == "semi_implicit_euler") ASSERT_EQ(o.table.at(k, "dq1"), dq) << k;
      else if (kind == "rk4") ASSERT_NEAR(o.table.at(k, "dq1"), simpson, 1e-13) << k;
      else ASSERT_NEAR(o.table.at(k, "dq1"), a / w * (std::cos(ph) - std::cos(w * t + ph)), 1e-7) << k;
      // the end_of_cycle response at t_{k+1}
      ASSERT_NEAR(o.table.at(k, "ddq1_real"), d(static_cast<double>(k + 1) * T), 1e-15) << k;
      for (int i = 0; i < 10; ++i) {
        const double ti = t + static_cast<double>(i) * h;
        dq = dq + h * ((0.0 + d(ti)) - 0.0);
        simpson += h / 6.0 * (d(ti) + 4.0 * d(ti + h / 2) + d(ti + h));
      }
    }
  }
}

// Limits above every |Q| change nothing; active limits clamp exactly; k = 0 is not rate limited.
TEST(LoopActuator, InactiveLimitsChangeNothingAndActiveOnesClamp) {
  const Outcome free = run(duffing());
  ASSERT_EQ(free.summary.status, RunStatus::ok);
  double max_abs = 0.0, max_step = 0.0;
  for (std::size_t k = 0; k < free.table.rows.size(); ++k) {
    max_abs = std::max(max_abs, std::abs(free.table.at(k, "Q1")));
    if (k > 0) max_step = std::max(max_step, std::abs(free.table.at(k, "Q1") - free.table.at(k - 1, "Q1")));
  }
  ASSERT_GT(max_abs, 1.0);
  json loose = duffing();
  loose["controller"]["actuator"] = {{"saturation", {2 * max_abs}}, {"rate_limit", {2e3 * max_step}}};
  const Outcome same = run(loose);
  EXPECT_EQ(same.table.rows, free.table.rows);
  EXPECT_EQ(same.table.header, free.table.header);

  const double Qmax = 0.5 * max_abs, R = 0.1 * max_step / 1e-3;
  json tight = duffing();
  tight["controller"]["actuator"] = {{"saturation", {Qmax}}, {"rate_limit", {R}}};
  const Outcome o = run(tight);
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  int saturated = 0, limited = 0;
  for (std::size_t k = 0; k < o.table.rows.size(); ++k) {
    const double Q = o.table.at(k, "Q1");
    ASSERT_LE(std::abs(Q), Qmax) << k;
    saturated += std::abs(Q) == Qmax;
    if (k > 0) {
      const double dQ = std::abs(Q - o.table.at(k - 1, "Q1"));
      ASSERT_LE(dQ, R * 1e-3 * (1 + 1e-12) + 1e-15) << k;
      limited += dQ > R * 1e-3 * (1 - 1e-9);
    }
  }
  EXPECT_GT(saturated, 0);
  EXPECT_GT(limited, 0);
  // Cycle 0: the command only saturated, not rate limited against a previous torque of 0.
  const double Q0 = free.table.at(0, "Q1");
  EXPECT_EQ(o.table.at(0, "Q1"), std::clamp(Q0, -Qmax, Qmax));
  // A rate limit alone: cycle 0 applies the command as it is, cycle 1 moves at most R·T from it.
  const double R0 = 0.1 * std::abs(Q0) / 1e-3;  // R0·T well below |Q_0|
  json rate = duffing();
  rate["controller"]["actuator"] = {{"rate_limit", {R0}}};
  const Outcome r = run(rate);
  EXPECT_EQ(r.table.at(0, "Q1"), Q0);
  EXPECT_LE(std::abs(r.table.at(1, "Q1") - Q0), R0 * 1e-3 * (1 + 1e-12));
}

// d = 0 and σ = 0: the same rows as without a sensor; a delay d shifts what the law receives.
TEST(LoopSensor, IdealSensorIsByteIdenticalAndDelayShiftsTheState) {
  const Outcome none = run(duffing());
  json ideal = duffing();
  ideal["controller"]["sensor"] = {{"delay", 0}, {"noise", {{"seed", 5}, {"q", {0.0}}, {"qdot", {0.0}}, {"ddq", {0.0}}}}};
  EXPECT_EQ(run(ideal).table.rows, none.table.rows);

  const long d = 3;
  const double lambda = 20.0;
  json delayed = duffing();
  delayed["controller"]["sensor"] = {{"delay", d}};
  const Outcome o = run(delayed);
  ASSERT_EQ(o.summary.status, RunStatus::ok);
  for (std::size_t k = 0; k < o.table.rows.size(); ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    const double qn = o.table.at(k, "q1_nom"), dqn = 0.5 * 1.0 * std::cos(1.0 * t + 0.0);
    const bool before = static_cast<long>(k) < d;
    const double q = before ? 0.05 : o.table.at(k - d, "q1"), dq = before ? 0.0 : o.table.at(k - d, "dq1");
    ASSERT_EQ(o.table.at(k, "s1"), dq - (dqn + lambda * (qn - q))) << k;
  }
}

// Two joints: channel j is q_j's noise, n + j dq_j's (eq. 17.3 with n = 2); with a delay of 1
// the pendulum's s_j of row k is recomputed from the true rows k − 1 and ν(k − 1, ·).
TEST(LoopSensor, TwoJointsUseTheirOwnChannels) {
  json j = json::parse(R"({"name": "p2", "duration": 0.3, "plant": {"m": 0.5, "L": 1.5, "g": 9.81,
      "disturbance": [{"offset": 0.1}, {"terms": [{"amplitude": 0.2, "omega": 5}]}]},
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "controller": {"law": "sliding_mode", "model": {"kind": "analytic"},
                   "sensor": {"delay": 1, "noise": {"seed": 5, "q": [1e-3, 2e-3], "qdot": [3e-3, 4e-3]}}},
    "integrator": {"kind": "rk4", "step": 2.5e-4}})");
  const Outcome o = run(j);
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  const double sq[2] = {1e-3, 2e-3}, sdq[2] = {3e-3, 4e-3}, a[2] = {0.3, 0.5}, w[2] = {1.2, 0.9};
  for (std::size_t k = 1; k < o.table.rows.size(); ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    for (int i = 0; i < 2; ++i) {
      const std::string n = std::to_string(i + 1);
      const long from = static_cast<long>(k) - 1;
      const double q = o.table.at(k - 1, "q" + n) + sq[i] * sensor_noise(5, from, i, 2);
      const double dq = o.table.at(k - 1, "dq" + n) + sdq[i] * sensor_noise(5, from, 2 + i, 2);
      const double qn = o.table.at(k, "q" + n + "_nom"), dqn = a[i] * w[i] * std::cos(w[i] * t);
      const double s = dq - (dqn + 20.0 * (qn - q));
      ASSERT_NEAR(o.table.at(k, "s" + n), s, 1e-12) << k << " joint " << n;
    }
  }
}

// fpt with a delay d: no response has arrived while k ≤ d, so r_k = ddqDes_k there.
TEST(LoopSensor, FptUsesTheDesiredAccelerationUntilAResponseArrives) {
  json j = duffing("fpt");
  j["controller"]["sensor"] = {{"delay", 4}, {"noise", {{"seed", 9}, {"ddq", {0.01}}}}};
  const Outcome o = run(j);
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  for (std::size_t k = 0; k <= 4; ++k) EXPECT_EQ(o.table.at(k, "ddq1_def"), o.table.at(k, "ddq1_des")) << k;
  EXPECT_NE(o.table.at(5, "ddq1_def"), o.table.at(5, "ddq1_des"));
  // The plant's state columns stay noise-free: the first row is the initial state.
  EXPECT_EQ(o.table.at(0, "q1"), 0.05);
}

// RFPT (eq. 4.11) receives f̃_{k−1−d} = f_{k−1−d} + σ ν(k−1−d, 2n): each r_k recomputed from the
// series' own (true) ddq1_real of row k − 1 − d, its ddq1_des and the previous ddq1_def.
TEST(LoopSensor, RfptReceivesTheNoisyResponseOfDPlusOneCyclesBefore) {
  const long d = 2;
  const double sigma = 0.05, K = 1e5, B = -1.0, A = 1e-5;
  json j = duffing("fpt");
  j["controller"]["adaptation"] = {{"kind", "rfpt"}};
  j["controller"]["sensor"] = {{"delay", d}, {"noise", {{"seed", 11}, {"q", {1e-4}}, {"ddq", {sigma}}}}};
  const Outcome o = run(j);
  ASSERT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  const Table& tb = o.table;
  for (std::size_t k = 0; k < tb.rows.size(); ++k) {
    const double des = tb.at(k, "ddq1_des");
    if (static_cast<long>(k) <= d) {
      ASSERT_EQ(tb.at(k, "ddq1_def"), des) << k;
      continue;
    }
    const std::size_t from = k - 1 - static_cast<std::size_t>(d);
    const double f = tb.at(from, "ddq1_real") + sigma * sensor_noise(11, static_cast<long>(from), 2, 1);
    const double h = f - des, norm = std::sqrt(h * h);
    const double Bf = B * std::tanh(A * norm), r_prev = tb.at(k - 1, "ddq1_def");
    const double r = norm > 1e-12 ? (1 + Bf) * r_prev + ((Bf * K) * h) / norm : r_prev;
    ASSERT_NEAR(tb.at(k, "ddq1_def"), r, 1e-13 * std::abs(r)) << k;
  }
}
