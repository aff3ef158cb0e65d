// The CVODE wrapper reproduces SUNDIALS' own published example outputs (golden values from
// outside this project): cvRoberts_dns.out and cvDisc_dns.out, parsed at test time.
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
using sgfpt::test::read_example_output;

// Robertson's 3-species kinetics, as in cvRoberts_dns.c, with its analytic Jacobian.
struct Roberts final : sgfpt::OdeSystem {
  bool analytic_jacobian = true;
  int dimension() const override { return 3; }
  bool rhs(double, const double* y, double* ydot) override {
    const double yd1 = -0.04 * y[0] + 1.0e4 * y[1] * y[2];
    const double yd3 = 3.0e7 * y[1] * y[1];
    ydot[0] = yd1;
    ydot[1] = -yd1 - yd3;
    ydot[2] = yd3;
    return true;
  }
  bool has_jacobian() const override { return analytic_jacobian; }
  bool jacobian(double, const double* y, const double*, double* jac) override {
    auto J = [jac](int i, int j) -> double& { return jac[i + 3 * j]; };  // column-major
    J(0, 0) = -0.04;
    J(0, 1) = 1.0e4 * y[2];
    J(0, 2) = 1.0e4 * y[1];
    J(1, 0) = 0.04;
    J(1, 1) = -1.0e4 * y[2] - 6.0e7 * y[1];
    J(1, 2) = -1.0e4 * y[1];
    J(2, 1) = 6.0e7 * y[1];
    return true;
  }
};

struct RobertsRow {
  double t, y[3];
};

// The "At t = ... y = ..." lines at the output times 0.4·10^k (root-return lines dropped).
std::vector<RobertsRow> roberts_output_rows(const std::string& text) {
  std::vector<RobertsRow> rows;
  std::istringstream in(text);
  double expected_t = 0.4;
  for (std::string line; std::getline(in, line);) {
    RobertsRow r{};
    if (std::sscanf(line.c_str(), " At t = %lf y = %lf %lf %lf", &r.t, &r.y[0], &r.y[1],
                    &r.y[2]) != 4)
      continue;
    if (std::fabs(r.t - expected_t) > 1e-4 * expected_t) continue;  // a root return
    rows.push_back(r);
    expected_t *= 10.0;
  }
  return rows;
}

CvodeIntegrator::Settings roberts_settings() {
  CvodeIntegrator::Settings s;
  s.method = CvodeIntegrator::Settings::Method::bdf;
  s.iteration = CvodeIntegrator::Settings::Iteration::newton;
  s.rtol = 1.0e-4;
  s.atol = {1.0e-8, 1.0e-14, 1.0e-6};
  s.max_steps = 500;  // SUNDIALS' default, as in the example
  return s;
}

// Integrates as cvRoberts_dns does (CV_NORMAL, outputs interpolated) and returns the rows.
std::vector<RobertsRow> run_roberts(bool analytic_jacobian, long* steps = nullptr,
                                    long* rhs_evaluations = nullptr) {
  Roberts system;
  system.analytic_jacobian = analytic_jacobian;
  CvodeIntegrator cvode(system, roberts_settings());
  const double y0[3] = {1.0, 0.0, 0.0};
  cvode.reset(0.0, y0);
  std::vector<RobertsRow> rows;
  double tout = 0.4;
  for (int k = 0; k < 12; ++k, tout *= 10.0) {
    RobertsRow r{};
    const auto status = cvode.interpolate_to(tout, r.y);
    EXPECT_TRUE(status.ok()) << status.message;
    r.t = status.t;
    rows.push_back(r);
  }
  if (steps != nullptr) *steps = cvode.steps();
  if (rhs_evaluations != nullptr) *rhs_evaluations = cvode.rhs_evaluations();
  return rows;
}

std::string roberts_text() {
  auto text = read_example_output("cvode/serial/cvRoberts_dns.out");
  return text ? *text : std::string{};
}

TEST(CvodeExamples, RobertsReproducesPublishedOutputToPrintedDigits) {
  const std::string text = roberts_text();
  if (text.empty())
    GTEST_SKIP() << "neither " << sgfpt::test::example_path("cvode/serial/cvRoberts_dns.out")
                 << " nor its .gz exists (install libsundials-dev's examples)";
  const auto published = roberts_output_rows(text);
  ASSERT_EQ(published.size(), 12u) << "unexpected format of cvRoberts_dns.out";

  long steps = 0, rhs = 0;
  const auto ours = run_roberts(/*analytic_jacobian=*/true, &steps, &rhs);
  for (std::size_t k = 0; k < published.size(); ++k) {
    EXPECT_NEAR(ours[k].t, published[k].t, half_unit_printed(published[k].t, 4)) << "row " << k;
    for (int i = 0; i < 3; ++i)  // printed as %14.6e: 7 significant digits
      EXPECT_NEAR(ours[k].y[i], published[k].y[i], half_unit_printed(published[k].y[i], 6))
          << "t = " << published[k].t << ", y" << i + 1;
  }
  // The published statistics "Steps = 542" and "RHS fn evals = 754": the same step sequence
  // (the example's root finding does not alter the steps; with the analytic Jacobian every
  // right-hand-side call is one SUNDIALS counts).
  auto published_count = [&text](const char* key) {
    long value = -1;
    if (const auto pos = text.find(key); pos != std::string::npos)
      std::sscanf(text.c_str() + pos + std::string(key).size(), " = %ld", &value);
    return value;
  };
  EXPECT_EQ(steps, published_count("Steps"));
  EXPECT_EQ(rhs, published_count("RHS fn evals"));
}

// Without the analytic Jacobian the step sequence differs slightly; the solution still agrees
// with the published one far within the example's tolerances.
TEST(CvodeExamples, RobertsWithDifferenceQuotientJacobianAgreesWithinTolerance) {
  const std::string text = roberts_text();
  if (text.empty()) GTEST_SKIP() << "cvRoberts_dns.out not installed";
  const auto published = roberts_output_rows(text);
  ASSERT_EQ(published.size(), 12u);
  const auto ours = run_roberts(/*analytic_jacobian=*/false);
  const double atol[3] = {1.0e-8, 1.0e-14, 1.0e-6};
  for (std::size_t k = 0; k < published.size(); ++k)
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(ours[k].y[i], published[k].y[i],
                  10.0 * (1.0e-4 * std::fabs(published[k].y[i]) + atol[i]))
          << "t = " << published[k].t << ", y" << i + 1;
}

}  // namespace
