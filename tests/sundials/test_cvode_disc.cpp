// Zero-order hold the SUNDIALS way: the CVODE wrapper reproduces every printed line of
// SUNDIALS' cvDisc_dns example (stop time + CVodeReInit at the discontinuity), parsed from
// the published cvDisc_dns.out at test time.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "example_output.hpp"
#include <sgfpt/integrators/cvode.hpp>

namespace {

using sgfpt::CvodeIntegrator;
using sgfpt::test::half_unit_printed;

// y' = -rate·y; cvDisc_dns switches rate from 1 (RHS1) to 5 (RHS2) at t = 1.
struct Decay final : sgfpt::OdeSystem {
  double rate = 1.0;
  int dimension() const override { return 1; }
  bool rhs(double, const double* y, double* ydot) override {
    ydot[0] = -rate * y[0];
    return true;
  }
};

struct Section {
  std::string title;
  std::vector<std::pair<double, double>> rows;  // (t, y), printed %12.8e
  long steps_before = -1, steps_after = -1;     // "Number of steps: a + b = c"
};

std::vector<Section> parse_disc(const std::string& text) {
  std::vector<Section> sections;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    double t = 0, y = 0;
    long a = 0, b = 0, c = 0;
    if (line.rfind("Discontinuity", 0) == 0) {
      sections.push_back(Section{line, {}, -1, -1});
    } else if (sections.empty()) {
      continue;
    } else if (std::sscanf(line.c_str(), " Number of steps: %ld + %ld = %ld", &a, &b, &c) == 3) {
      sections.back().steps_before = a;
      sections.back().steps_after = b;
    } else if (std::sscanf(line.c_str(), " %lf %lf", &t, &y) == 2) {
      sections.back().rows.emplace_back(t, y);
    }
  }
  return sections;
}

CvodeIntegrator::Settings disc_settings() {
  CvodeIntegrator::Settings s;  // BDF, Newton, dense, difference-quotient Jacobian
  s.method = CvodeIntegrator::Settings::Method::bdf;
  s.rtol = 1.0e-3;
  s.atol = {1.0e-4};
  return s;
}

enum class Kind { jump_in_solution, reinit_at_rhs_jump, rhs_jump_without_reinit };

// Mirrors cvDisc_dns.c: CV_ONE_STEP with a stop time, printing every step.
Section run_case(CvodeIntegrator& cvode, Decay& system, Kind kind) {
  Section out;
  double y = 1.0;
  system.rate = 1.0;
  cvode.reset(0.0, &y);
  const long start = cvode.steps();
  out.rows.emplace_back(0.0, y);
  for (double t = 0.0; t < 1.0;) {
    const auto status = cvode.step_once(1.0, &y);
    EXPECT_TRUE(status.ok()) << status.message;
    t = status.t;
    out.rows.emplace_back(t, y);
  }
  out.steps_before = cvode.steps() - start;
  if (kind == Kind::jump_in_solution) y = 1.0;
  if (kind == Kind::reinit_at_rhs_jump || kind == Kind::rhs_jump_without_reinit) system.rate = 5.0;
  if (kind != Kind::rhs_jump_without_reinit) cvode.reset(1.0, &y);
  out.rows.emplace_back(1.0, y);
  for (double t = 1.0; t < 2.0;) {
    const auto status = cvode.step_once(2.0, &y);
    EXPECT_TRUE(status.ok()) << status.message;
    t = status.t;
    out.rows.emplace_back(t, y);
  }
  out.steps_after = cvode.steps() - start - out.steps_before;
  return out;
}

void expect_same_printout(const Section& ours, const Section& published) {
  SCOPED_TRACE(published.title);
  ASSERT_EQ(ours.rows.size(), published.rows.size());
  for (std::size_t k = 0; k < ours.rows.size(); ++k) {
    const auto [t, y] = published.rows[k];
    EXPECT_NEAR(ours.rows[k].first, t, half_unit_printed(t, 8)) << "line " << k;
    EXPECT_NEAR(ours.rows[k].second, y, half_unit_printed(y, 8)) << "line " << k;
  }
  EXPECT_EQ(ours.steps_before, published.steps_before);
  EXPECT_EQ(ours.steps_after, published.steps_after);
}

class CvodeDisc : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto text = sgfpt::test::read_example_output("cvode/serial/cvDisc_dns.out");
    if (!text)
      GTEST_SKIP() << "neither " << sgfpt::test::example_path("cvode/serial/cvDisc_dns.out")
                   << " nor its .gz exists (install libsundials-dev's examples)";
    published_ = parse_disc(*text);
    ASSERT_EQ(published_.size(), 3u) << "unexpected format of cvDisc_dns.out";
  }
  std::vector<Section> published_;
};

TEST_F(CvodeDisc, EveryCaseReproducesThePrintedSteps) {
  // One integrator object for all three cases, re-initialised like the example's cvode_mem.
  Decay system;
  CvodeIntegrator cvode(system, disc_settings());
  expect_same_printout(run_case(cvode, system, Kind::jump_in_solution), published_[0]);
  expect_same_printout(run_case(cvode, system, Kind::reinit_at_rhs_jump), published_[1]);
  expect_same_printout(run_case(cvode, system, Kind::rhs_jump_without_reinit), published_[2]);
}

// The zero-order-hold call pattern: advance_to (CV_NORMAL + stop time), change the input,
// reset, advance_to — lands on the same values and takes the same steps as the example's
// explicit treatment of the discontinuity (Case 1).
TEST_F(CvodeDisc, ZeroOrderHoldWithAdvanceToMatchesCase1) {
  const Section& p = published_[1];
  Decay system;
  CvodeIntegrator cvode(system, disc_settings());
  double y = 1.0;
  cvode.reset(0.0, &y);
  auto status = cvode.advance_to(1.0, &y);
  ASSERT_TRUE(status.ok()) << status.message;
  EXPECT_EQ(status.t, 1.0);
  const auto at_one = p.rows[static_cast<std::size_t>(p.steps_before)];
  EXPECT_NEAR(y, at_one.second, half_unit_printed(at_one.second, 8));
  EXPECT_EQ(cvode.steps(), p.steps_before);

  system.rate = 5.0;  // the input changes at t = 1: re-initialise there
  cvode.reset(1.0, &y);
  status = cvode.advance_to(2.0, &y);
  ASSERT_TRUE(status.ok()) << status.message;
  EXPECT_EQ(status.t, 2.0);
  EXPECT_EQ(cvode.time(), 2.0);
  EXPECT_NEAR(y, p.rows.back().second, half_unit_printed(p.rows.back().second, 8));
  EXPECT_EQ(cvode.steps(), p.steps_before + p.steps_after);  // cumulative across the ReInit
  EXPECT_GT(cvode.rhs_evaluations(), cvode.steps());
}

}  // namespace
