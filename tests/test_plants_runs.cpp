// The plants of docs/model.md §14 in runs: every integrator on every new plant, SGFPT against a
// ±20 % model, the descriptor's validation, and an accuracy study (docs/accuracy.md) whose
// fixed-step methods show their orders of convergence. The plants' formulas are in test_plants.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/simulation.hpp>

using namespace sgfpt;
using nlohmann::json;

namespace {

constexpr double kPi = std::numbers::pi;

// q1 = 30°(1 − cos 2πt), q2 = 45°(1 − cos 2πt) for the arm: o + o sin(2πt − π/2); 0.5 sin t for
// the oscillators.
json trajectory(const std::string& plant) {
  auto joint = [](double o, double w) {
    return json{{"offset", o}, {"terms", {{{"amplitude", o}, {"omega", w}, {"phase", -kPi / 2}}}}};
  };
  if (plant == "two_link_arm") return {{"q1", joint(kPi / 6, 2 * kPi)}, {"q2", joint(kPi / 4, 2 * kPi)}};
  return {{"q1", {{"terms", {{{"amplitude", 0.5}, {"omega", 1.0}}}}}}};
}

int joints(const std::string& plant) { return plant == "two_link_arm" ? 2 : 1; }

// A run 0.05 rad off the trajectory (qN(0) = 0) in every joint, exact model, no adaptation.
json descriptor(const std::string& plant, const json& integrator, double duration = 2.0) {
  const int n = joints(plant);
  json q = json::array(), dq = json::array();
  for (int i = 0; i < n; ++i) q.push_back(0.05), dq.push_back(0.0);
  return {{"name", plant},
          {"duration", duration},
          {"plant", {{"kind", plant}}},
          {"trajectory", trajectory(plant)},
          {"initial_state", {{"q", q}, {"qdot", dq}}},
          {"controller", {{"model", {{"kind", "exact"}}}, {"adaptation", {{"kind", "none"}}}}},
          {"integrator", integrator},
          {"metrics", {{"from", duration / 2}}}};
}

RunSummary run(const json& j) { return Simulation(io::parse_descriptor(j)).run(nullptr); }

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

const char* const kNewPlants[] = {"two_link_arm", "duffing", "van_der_pol"};

const json kIntegrators[] = {
    {{"kind", "euler"}, {"step", 1e-4}},
    {{"kind", "semi_implicit_euler"}, {"step", 1e-4}},
    {{"kind", "rk4"}, {"step", 5e-4}},
    {{"kind", "cvode"}},
    {{"kind", "arkode"}},
};

// The pointers of a descriptor's problems ("" when it parses).
std::vector<io::Issue> issues(const json& j) {
  try {
    io::parse_descriptor(j);
  } catch (const io::DescriptorError& e) {
    return e.issues();
  }
  return {};
}

void expect_issue(const json& j, const std::string& pointer, const std::string& text = "") {
  const std::vector<io::Issue> is = issues(j);
  const bool found = std::any_of(is.begin(), is.end(), [&](const io::Issue& i) {
    return i.pointer == pointer && i.message.find(text) != std::string::npos;
  });
  EXPECT_TRUE(found) << "no issue at " << pointer << " containing '" << text << "' for " << j.dump();
}

}  // namespace

TEST(PlantsRun, EveryIntegratorTracksEveryNewPlantWithTheExactModel) {
  for (const char* plant : kNewPlants)
    for (const json& integrator : kIntegrators) {
      const RunSummary s = run(descriptor(plant, integrator));
      ASSERT_EQ(s.status, RunStatus::ok) << plant << " " << integrator.dump() << ": " << s.message;
      ASSERT_EQ(static_cast<int>(s.max_abs_error.size()), joints(plant));
      // From 0.05 rad off, over t ≥ 1 s, measured with every integrator: duffing and van_der_pol
      // 9.5e-4 … 9.8e-4; the arm 1.24e-2, the same for all five: the zero-order hold of its fast
      // trajectory (jerk ~200 rad/s³ over T = 1 ms) against the kinematic block's Λ² = 16.
      const double bound = plant == std::string("two_link_arm") ? 2e-2 : 2e-3;
      EXPECT_LT(max_of(s.max_abs_error), bound) << plant << " " << integrator.dump();
      std::printf("%s %s: max |e| over t >= 1 s = %.3g\n", plant, integrator["kind"].get<std::string>().c_str(),
                  max_of(s.max_abs_error));
    }
}

namespace {
// An `analytic` model off by ±20 %, with adaptation `kind` (none or sgfpt), over 6 s.
json mismatched(const std::string& plant, const std::string& kind) {
  json d = descriptor(plant, {{"kind", "rk4"}, {"step", 5e-4}}, 6.0);
  d["controller"]["model"] = plant == "two_link_arm" ? json{{"kind", "analytic"}, {"me", 2.4}, {"I1", 0.1}}
                                                     : json{{"kind", "analytic"}, {"m", 0.8}, {"k3", 1.2}};
  d["controller"]["adaptation"] = {{"kind", kind}};
  if (kind == "sgfpt") d["controller"]["adaptation"]["A"] = -8.0;
  d["metrics"]["from"] = 2.0;
  return d;
}
}  // namespace

TEST(PlantsRun, SgfptCompensatesAModelOffByTwentyPercent) {
  for (const char* plant : {"two_link_arm", "duffing"}) {
    const RunSummary none = run(mismatched(plant, "none")), adaptive = run(mismatched(plant, "sgfpt"));
    ASSERT_EQ(none.status, RunStatus::ok) << none.message;
    ASSERT_EQ(adaptive.status, RunStatus::ok) << adaptive.message;
    std::printf("%s: max |e| over t >= 2 s: none %.3g, sgfpt %.3g\n", plant, max_of(none.max_abs_error),
                max_of(adaptive.max_abs_error));
    // Measured (rk4 at 5e-4, A = −8, no tuner): arm none 0.105, sgfpt 4.3e-3; duffing none
    // 1.95e-3, sgfpt 3.8e-5.
    EXPECT_LT(max_of(adaptive.max_abs_error), 0.2 * max_of(none.max_abs_error)) << plant;
    EXPECT_LT(max_of(adaptive.max_abs_error), plant == std::string("duffing") ? 2e-4 : 1e-2) << plant;
  }
}

TEST(PlantsRun, ValidationNamesThePointer) {
  for (const char* plant : kNewPlants) {
    const json base = descriptor(plant, kIntegrators[2]);
    EXPECT_TRUE(issues(base).empty()) << plant;
    for (const char* kind : {"affine", "soft", "fully_soft"}) {
      json d = base;
      d["controller"]["model"]["kind"] = kind;
      expect_issue(d, "/controller/model/kind", "does not apply to plant");
    }
    json d = base;
    d["plant"]["L"] = 1.0;
    expect_issue(d, "/plant/L", "unknown key 'L'");
    d = base;
    d["initial_state"]["q"] = json::array({0.1, 0.2, 0.3});
    expect_issue(d, "/initial_state/q", "expected an array of");
    d = base;
    d["trajectory"]["q3"] = {{"offset", 0.0}};
    expect_issue(d, "/trajectory/q3", "unknown key 'q3'");
  }
  json d = descriptor("two_link_arm", kIntegrators[2]);
  d["trajectory"].erase("q2");
  expect_issue(d, "/trajectory/q2", "required key 'q2' is missing");
  d = descriptor("two_link_arm", kIntegrators[2]);
  d["plant"]["me"] = 0.0;
  d["plant"]["I1"] = -0.1;
  expect_issue(d, "/plant/me", "> 0");
  expect_issue(d, "/plant/I1", ">= 0");
  d = descriptor("duffing", kIntegrators[2]);
  d["plant"]["m"] = -1.0;
  expect_issue(d, "/plant/m", "> 0");
  d = descriptor("van_der_pol", kIntegrators[2]);
  d["controller"]["model"] = {{"kind", "analytic"}, {"k3", 1.0}};
  expect_issue(d, "/controller/model/k3");
}

namespace {
// A short open-loop accuracy study of `plant`: euler and rk4 ladders halving the step, in the
// asymptotic range (on the arm euler from 0.0125 s fits an order 1.13, from 0.003125 s 1.03).
accuracy::AccuracyResult study(const std::string& plant) {
  json experiment = descriptor(plant, kIntegrators[2], 1.0);
  experiment["controller"]["period"] = 0.05;
  const json s = {{"name", plant + "_orders"},
                  {"experiment", experiment},
                  {"candidates", {{{"kind", "euler"}, {"steps", {0.003125, 0.0015625, 0.00078125}}},
                                  {{"kind", "rk4"}, {"steps", {0.025, 0.0125, 0.00625}}}}},
                  {"modes", {"open_loop"}}};
  return accuracy::run_study(accuracy::parse_study(s, "."));
}
double order_of(const accuracy::AccuracyResult& r, const std::string& label) {
  for (const accuracy::OrderFit& f : r.orders)
    if (f.label == label && f.mode == accuracy::AccuracyMode::open_loop && f.order) return *f.order;
  ADD_FAILURE() << "no order for " << label;
  return 0;
}
}  // namespace

TEST(PlantsRun, AccuracyStudyShowsTheOrdersOfEulerAndRk4) {
  for (const char* plant : kNewPlants) {
    const accuracy::AccuracyResult r = study(plant);
    for (const accuracy::AccuracyRow& row : r.rows) EXPECT_TRUE(row.error.has_value()) << plant << " " << row.label;
    const double euler = order_of(r, "euler"), rk4 = order_of(r, "rk4");
    std::printf("%s open loop: euler order %.3f, rk4 order %.3f\n", plant, euler, rk4);
    EXPECT_NEAR(euler, 1.0, 0.1) << plant;
    EXPECT_NEAR(rk4, 4.0, 0.3) << plant;
  }
}
