// Suites at the library level: counter-based Monte Carlo sampling, grid expansion, run ids,
// pointers applied to the base.
#include <gtest/gtest.h>

#include <cmath>

#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/suite/suite.hpp>
#include <sgfpt/suite/suite_sampling.hpp>
#include "suite_test_util.hpp"

namespace io = sgfpt::io;
namespace suite = sgfpt::suite;
using nlohmann::ordered_json;

namespace {

ordered_json mc_suite(long samples, std::uint64_t seed) {
  return ordered_json::parse(R"({"name": "mc", "monte_carlo": {"base": )" + suite_test::quick_base(1.0, 10) +
                             R"(, "samples": )" + std::to_string(samples) + R"(, "seed": )" + std::to_string(seed) +
                             R"(, "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}, "/plant/L": {"normal": [1.5, 0.05]}}}})");
}

}  // namespace

TEST(SuiteSampling, CounterBasedValuesDependOnlyOnSeedIndexAndParameter) {
  EXPECT_EQ(suite::counter_bits(7, 3, 1, 0), suite::counter_bits(7, 3, 1, 0));
  EXPECT_NE(suite::counter_bits(7, 3, 1, 0), suite::counter_bits(7, 3, 0, 0));
  EXPECT_NE(suite::counter_bits(7, 3, 1, 0), suite::counter_bits(7, 4, 1, 0));
  EXPECT_NE(suite::counter_bits(7, 3, 1, 0), suite::counter_bits(8, 3, 1, 0));
  // Sample i alone, in a small suite and in a large one: the same values.
  const suite::Suite small = suite::Suite::from_json(mc_suite(10, 7), ".");
  const suite::Suite large = suite::Suite::from_json(mc_suite(1000, 7), ".");
  const std::vector<suite::SampledParameter> params = {
      {"/plant/m", suite::Distribution::uniform, 0.4, 0.6}, {"/plant/L", suite::Distribution::normal, 1.5, 0.05}};
  for (long i : {0L, 3L, 9L}) {
    const std::vector<double> alone = suite::monte_carlo_values(7, i, params);
    const suite::SuiteRun a = small.run(i), b = large.run(i);
    ASSERT_EQ(a.values.size(), 2u);
    EXPECT_EQ(a.values[0].get<double>(), alone[0]);
    EXPECT_EQ(a.values[1].get<double>(), alone[1]);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(small.config(i).plant.as<sgfpt::PlantParams>().m, alone[0]);
    EXPECT_EQ(small.config(i).plant.as<sgfpt::PlantParams>().L, alone[1]);
  }
  EXPECT_EQ(large.run_id(999), "mc-0999");
}

TEST(SuiteSampling, DistributionsHaveTheirMoments) {
  const int n = 1000;
  double su = 0, sn = 0, sn2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = suite::sample_uniform(7, static_cast<std::uint64_t>(i), 0, 0.4, 0.6);
    const double z = suite::sample_normal(7, static_cast<std::uint64_t>(i), 1, 1.5, 0.05);
    su += u, sn += z, sn2 += z * z, lo = std::min(lo, u), hi = std::max(hi, u);
  }
  const double mu = su / n, mn = sn / n, sd = std::sqrt(sn2 / n - mn * mn);
  // Standard errors: uniform 0.2/sqrt(12 n) = 0.0018, normal 0.05/sqrt(n) = 0.0016; 4 sigma.
  EXPECT_NEAR(mu, 0.5, 0.0074);
  EXPECT_NEAR(mn, 1.5, 0.0064);
  EXPECT_NEAR(sd, 0.05, 0.005);
  EXPECT_GE(lo, 0.4);
  EXPECT_LT(hi, 0.6);
  EXPECT_LT(lo, 0.41);
  EXPECT_GT(hi, 0.59);
}

TEST(SuiteExpansion, GridIsTheCartesianProductLastParameterFastest) {
  const suite::Suite s = suite::Suite::from_json(ordered_json::parse(R"({"name": "g", "grid": {"base": )" +
      suite_test::quick_base(1.0, 10) + R"(, "parameters": {"/controller/adaptation/A": [-2, -4],
      "/kinematics/lambda": [2, 3, 5]}}})"), ".");
  ASSERT_EQ(s.size(), 6);
  EXPECT_EQ(s.columns(), (std::vector<std::string>{"/controller/adaptation/A", "/kinematics/lambda"}));
  const suite::SuiteRun r = s.run(4);  // A index 1, lambda index 1
  EXPECT_EQ(r.id, "grid-0004");
  EXPECT_EQ(r.values[0], -4);
  EXPECT_EQ(r.values[1], 3);
  const sgfpt::ExperimentConfig c = s.config(4);
  EXPECT_EQ(c.controller.adaptation.A, -4.0);
  EXPECT_EQ(c.lambda, 3.0);  // absent from the base: created from its defaults
  EXPECT_EQ(c.name, "quick-grid-0004");
  EXPECT_EQ(c.controller.adaptation.tuner.kind, sgfpt::TunerKind::forgetting_buffer);
  // The resolved suite gives the same runs.
  const suite::Suite again = suite::Suite::from_json(s.resolved(), ".");
  EXPECT_EQ(again.resolved(), s.resolved());
  EXPECT_EQ(again.run(4).descriptor, r.descriptor);
}

TEST(SuiteExpansion, ProblemsNameTheirPointers) {
  auto issues = [](const std::string& text) {
    try {
      (void)suite::Suite::from_json(ordered_json::parse(text), ".");
    } catch (const io::DescriptorError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = suite_test::quick_base(1.0, 10);
  EXPECT_NE(issues(R"({"name": "g", "grid": {"base": )" + base + R"(, "parameters": {"/controller/adaptation/AA": [1]}}})")
                .find("/grid/parameters/~1controller~1adaptation~1AA: "), std::string::npos);
  EXPECT_NE(issues(R"({"name": "g", "grid": {"base": )" + base + R"(, "parameters": {"/plant/m": [0.5, -1]}}})")
                .find("/grid/parameters/~1plant~1m/1: run 'grid-0001': /plant/m:"), std::string::npos);
  EXPECT_NE(issues(R"({"name": "m", "monte_carlo": {"base": )" + base + R"(, "samples": 3, "parameters": {"/plant/m": {"normal": [0.5, 0]}}}})")
                .find("/monte_carlo/parameters/~1plant~1m/normal/1: "), std::string::npos);
  EXPECT_NE(issues(R"({"name": "m", "monte_carlo": {"base": )" + base + R"(, "samples": 3, "parameters": {"/plant/m": {"unifrom": [0.4, 0.6]}}}})")
                .find("did you mean 'uniform'"), std::string::npos);
  EXPECT_NE(issues(R"({"name": "m", "monte_carlo": [{"base": )" + base + R"(, "samples": 3, "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}}},
                {"base": )" + base + R"(, "samples": 3, "parameters": {"/plant/L": {"uniform": [1, 2]}}}]})")
                .find("/monte_carlo/1/name: block name 'mc' is used twice"), std::string::npos);
  EXPECT_NE(issues(R"({"name": "e", "experimnts": []})").find("did you mean 'experiments'"), std::string::npos);
}
