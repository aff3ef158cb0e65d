// Run failures are statuses with a message, never crashes; configuration and programming
// errors are exceptions with a clear message.
#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <sgfpt/integrators/arkode.hpp>
#include <sgfpt/integrators/cvode.hpp>
#include <sgfpt/integrators/sundials_support.hpp>
#include "test_problems.hpp"

namespace {

using sgfpt::ArkodeIntegrator;
using sgfpt::CvodeIntegrator;
using sgfpt::IntegrationStatus;
using sgfpt::test::KnownSolution;
using Code = IntegrationStatus::Code;

// y' = -y, refusing (or throwing) once t passes a threshold.
struct Fragile final : sgfpt::OdeSystem {
  double refuse_after = 1e300;
  double throw_after = 1e300;
  int dimension() const override { return 1; }
  bool rhs(double t, const double* y, double* ydot) override {
    if (t > throw_after) throw std::domain_error("plant left its domain");
    ydot[0] = -y[0];
    return t <= refuse_after;
  }
};

template <class Integrator>
void expect_too_much_work(Integrator& integrator, const std::string& flag) {
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0);
  integrator.reset(0.0, y.data());
  IntegrationStatus status;
  EXPECT_NO_THROW(status = integrator.advance_to(100.0, y.data()));
  EXPECT_EQ(status.code, Code::too_much_work);
  EXPECT_FALSE(status.ok());
  EXPECT_GT(status.t, 0.0);
  EXPECT_LT(status.t, 100.0);
  EXPECT_EQ(integrator.time(), status.t);
  EXPECT_NE(status.message.find("too_much_work"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find(flag), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("mxstep"), std::string::npos) << status.message;
  EXPECT_EQ(integrator.steps(), 5);
  // The state returned is the last one reached, and it is accurate there.
  EXPECT_LT(KnownSolution::error(status.t, y.data()), 1e-5);
}

TEST(SundialsFailures, CvodeMaxStepsIsTooMuchWork) {
  KnownSolution system;
  CvodeIntegrator::Settings s;
  s.method = CvodeIntegrator::Settings::Method::bdf;  // BDF/Newton here, Adams elsewhere
  s.max_steps = 5;
  CvodeIntegrator cvode(system, s);
  expect_too_much_work(cvode, "CV_TOO_MUCH_WORK");
}

TEST(SundialsFailures, ArkodeMaxStepsIsTooMuchWork) {
  KnownSolution system;
  ArkodeIntegrator::Settings s;
  s.max_steps = 5;
  ArkodeIntegrator arkode(system, s);
  expect_too_much_work(arkode, "ARK_TOO_MUCH_WORK");
}

TEST(SundialsFailures, ImpossibleToleranceIsTooMuchAccuracy) {
  KnownSolution system;
  CvodeIntegrator::Settings s;
  s.method = CvodeIntegrator::Settings::Method::bdf;
  s.rtol = 1e-20;
  s.atol = {1e-30};
  CvodeIntegrator cvode(system, s);
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0);
  cvode.reset(0.0, y.data());
  const auto status = cvode.advance_to(1.0, y.data());
  EXPECT_EQ(status.code, Code::too_much_accuracy) << status.message;
  EXPECT_NE(status.message.find("CV_TOO_MUCH_ACC"), std::string::npos) << status.message;
}

template <class Integrator>
void expect_rhs_failure(const typename Integrator::Settings& s, const std::string& flag) {
  Fragile system;
  system.refuse_after = 0.5;
  Integrator integrator(system, s);
  double y = 1.0;
  integrator.reset(0.0, &y);
  ASSERT_TRUE(integrator.advance_to(0.4, &y).ok());
  const auto status = integrator.advance_to(1.0, &y);
  EXPECT_EQ(status.code, Code::rhs_failure) << status.message;
  EXPECT_NE(status.message.find(flag), std::string::npos) << status.message;
  EXPECT_GE(status.t, 0.4);
  if constexpr (std::is_same_v<Integrator, CvodeIntegrator>) {
    EXPECT_LE(status.t, 0.5 + 1e-12) << status.message;
    EXPECT_NEAR(y, std::exp(-status.t), 1e-6);  // the state returned belongs to status.t
  } else {  // ARKODE: status.t is the failed attempt's; y is the last step's, at or before it
    EXPECT_LE(status.t, 0.5 + 0.2) << status.message;
    EXPECT_GE(y, std::exp(-status.t) - 1e-6);
    EXPECT_LE(y, std::exp(-0.4) + 1e-6);
  }
  // A fresh start is possible after a failure.
  system.refuse_after = 1e300;
  y = 1.0;
  integrator.reset(0.0, &y);
  EXPECT_TRUE(integrator.advance_to(1.0, &y).ok());
  EXPECT_NEAR(y, std::exp(-1.0), 1e-6);
}

TEST(SundialsFailures, RefusedRhsIsRhsFailure) {
  CvodeIntegrator::Settings bdf;  // Newton with difference-quotient Jacobians
  bdf.method = CvodeIntegrator::Settings::Method::bdf;
  expect_rhs_failure<CvodeIntegrator>(bdf, "CV_");
  CvodeIntegrator::Settings adams;
  adams.method = CvodeIntegrator::Settings::Method::adams;
  expect_rhs_failure<CvodeIntegrator>(adams, "CV_");
  expect_rhs_failure<ArkodeIntegrator>({}, "ARK_");
}

TEST(SundialsFailures, ExceptionFromRhsPassesThroughUnchanged) {
  Fragile system;
  system.throw_after = 0.5;
  CvodeIntegrator cvode(system, {});
  CvodeIntegrator::Settings bdf;
  bdf.method = CvodeIntegrator::Settings::Method::bdf;
  CvodeIntegrator cvode_bdf(system, bdf);
  ArkodeIntegrator arkode(system, {});
  double y = 1.0;
  cvode.reset(0.0, &y);
  EXPECT_THROW(cvode.advance_to(1.0, &y), std::domain_error);
  y = 1.0;
  cvode_bdf.reset(0.0, &y);
  EXPECT_THROW(cvode_bdf.advance_to(1.0, &y), std::domain_error);
  y = 1.0;
  arkode.reset(0.0, &y);
  EXPECT_THROW(arkode.advance_to(1.0, &y), std::domain_error);
}

TEST(SundialsFailures, BadSettingsAreRejected) {
  KnownSolution system;
  auto cvode_with = [&](auto change) {
    CvodeIntegrator::Settings s;
    change(s);
    return CvodeIntegrator(system, s);
  };
  EXPECT_THROW(cvode_with([](auto& s) { s.rtol = 0.0; }), std::invalid_argument);
  EXPECT_THROW(cvode_with([](auto& s) { s.rtol = std::nan(""); }), std::invalid_argument);
  EXPECT_THROW(cvode_with([](auto& s) { s.atol = {1e-8, 1e-8}; }), std::invalid_argument);
  EXPECT_THROW(cvode_with([](auto& s) { s.atol = {1e-8, 1e-8, -1.0, 1e-8}; }),
               std::invalid_argument);
  EXPECT_THROW(cvode_with([](auto& s) { s.max_steps = 0; }), std::invalid_argument);
  EXPECT_NO_THROW(cvode_with([](auto& s) { s.atol = {1e-8, 1e-9, 1e-10, 1e-11}; }));

  auto arkode_with = [&](auto change) {
    ArkodeIntegrator::Settings s;
    change(s);
    return ArkodeIntegrator(system, s);
  };
  try {
    arkode_with([](auto& s) { s.table = "DOPRI"; });
    ADD_FAILURE() << "unknown table accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ARKODE_DORMAND_PRINCE_7_4_5"), std::string::npos);
  }
  EXPECT_THROW(arkode_with([](auto& s) { s.table = "ARKODE_KNOTH_WOLKE_3_3"; }),
               std::invalid_argument);  // no embedding: adaptive impossible
  EXPECT_NO_THROW(arkode_with([](auto& s) {
    s.table = "ARKODE_KNOTH_WOLKE_3_3";
    s.fixed_step = 1e-3;
  }));
  EXPECT_THROW(arkode_with([](auto& s) { s.fixed_step = -1e-3; }), std::invalid_argument);
}

TEST(SundialsFailures, MisuseIsALogicError) {
  KnownSolution system;
  CvodeIntegrator cvode(system, {});
  std::array<double, KnownSolution::n> y = KnownSolution::exact(0.0);
  EXPECT_THROW(cvode.advance_to(1.0, y.data()), std::logic_error);  // no reset yet
  cvode.reset(1.0, y.data());
  EXPECT_THROW(cvode.advance_to(0.5, y.data()), std::invalid_argument);  // backwards
  const auto same = cvode.advance_to(1.0, y.data());                      // zero length
  EXPECT_TRUE(same.ok());
  EXPECT_EQ(same.t, 1.0);
}

TEST(SundialsFailures, CheckNamesFunctionFlagAndFlagName) {
  try {
    sgfpt::integrators::detail::check_cvode(CV_ILL_INPUT, "CVodeInit");
    ADD_FAILURE() << "no exception";
  } catch (const sgfpt::integrators::detail::SundialsError& e) {
    EXPECT_EQ(e.function(), "CVodeInit");
    EXPECT_EQ(e.flag(), CV_ILL_INPUT);
    EXPECT_STREQ(e.what(), "CVodeInit failed with flag -22 (CV_ILL_INPUT)");
  }
  try {
    sgfpt::integrators::detail::check_arkode(ARK_MEM_NULL, "ERKStepSetTable");
    ADD_FAILURE() << "no exception";
  } catch (const sgfpt::integrators::detail::SundialsError& e) {
    EXPECT_NE(std::string(e.what()).find("ARK_MEM_NULL"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(sgfpt::integrators::detail::check_cvode(CV_TSTOP_RETURN, "CVode"));
}

}  // namespace
