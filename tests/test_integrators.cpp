// Convergence orders of the fixed-step integrators on x'' = −ω² x (exact: cos ωt); the same
// methods through the runtime Integrator interface and the registry by name.
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <sgfpt/integrators/convergence_order.hpp>
#include <sgfpt/integrators/euler.hpp>
#include <sgfpt/integrators/rk4.hpp>
#include <sgfpt/integrators/semi_implicit_euler.hpp>
#include <sgfpt/config.hpp>
#include <sgfpt/integrator_params.hpp>
#include <sgfpt/integrator_registry.hpp>
#include <sgfpt/integrators/fixed_step.hpp>

using namespace sgfpt;

namespace {

struct Oscillator {
  double omega2 = 4.0;
  Eigen::Vector2d operator()(const Eigen::Vector2d& x) const {
    return Eigen::Vector2d(x[1], -omega2 * x[0]);
  }
};

template <class Integrator>
double error_at_one(double dt) {
  Oscillator f;
  Eigen::Vector2d x(1.0, 0.0);
  const long n = std::lround(1.0 / dt);
  for (long i = 0; i < n; ++i) Integrator::step(f, x, dt);
  return std::fabs(x[0] - std::cos(2.0));
}

template <class Integrator>
double fitted_order(const std::vector<double>& steps) {
  std::vector<double> errors;
  for (double h : steps) errors.push_back(error_at_one<Integrator>(h));
  return log_log_slope(steps, errors).value_or(NAN);
}

}  // namespace

template <class I>
class FixedStepOrder : public ::testing::Test {};
using FixedSteppers = ::testing::Types<Euler, SemiImplicitEuler, Rk4>;
TYPED_TEST_SUITE(FixedStepOrder, FixedSteppers);

TYPED_TEST(FixedStepOrder, SlopeOfLogErrorIsTheOrder) {
  const std::vector<double> steps =
      TypeParam::order == 4 ? std::vector<double>{2e-2, 1e-2, 5e-3, 2.5e-3}
                            : std::vector<double>{1e-3, 5e-4, 2.5e-4, 1.25e-4};
  EXPECT_NEAR(fitted_order<TypeParam>(steps), TypeParam::order, 0.1) << TypeParam::name;
}

TEST(Euler, UsesTheOldStateForBothPositionAndVelocity) {  // paper-exact: x ← x + dt f(x)
  Oscillator f;
  Eigen::Vector2d x(1.0, 0.5);
  Euler::step(f, x, 0.1);
  EXPECT_DOUBLE_EQ(x[0], 1.0 + 0.1 * 0.5);
  EXPECT_DOUBLE_EQ(x[1], 0.5 + 0.1 * (-4.0));
}

TEST(SemiImplicitEuler, PositionUsesTheNewVelocity) {
  Oscillator f;
  Eigen::Vector2d x(1.0, 0.5);
  SemiImplicitEuler::step(f, x, 0.1);
  EXPECT_DOUBLE_EQ(x[1], 0.5 + 0.1 * (-4.0));
  EXPECT_DOUBLE_EQ(x[0], 1.0 + 0.1 * x[1]);
}

// ---- the runtime interface (integrators/integrator.hpp) ----

namespace {

struct OscillatorOde final : OdeSystem {
  bool refuse = false;
  int dimension() const override { return 2; }
  bool rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -4.0 * y[0];
    return !refuse;
  }
};

}  // namespace

TYPED_TEST(FixedStepOrder, OverAnOdeSystemItIsTheInlinedTemplate) {
  OscillatorOde ode;
  FixedStepIntegrator<TypeParam> integrator(ode, 1e-3);
  double y[2] = {1.0, 0.0};
  ASSERT_TRUE(integrator.advance(0.0, 0.5, y).ok());
  ASSERT_TRUE(integrator.advance(0.5, 1.0, y).ok());
  Oscillator f;
  Eigen::Vector2d x(1.0, 0.0);
  EXPECT_EQ(FixedStep<TypeParam>{1e-3}.advance(f, 0.0, 1.0, x), 1000);
  EXPECT_NEAR(y[0], x[0], 1e-14);
  EXPECT_NEAR(y[1], x[1], 1e-14);
  EXPECT_EQ(integrator.steps(), 1000);
  EXPECT_EQ(integrator.rhs_evaluations(), 1000 * TypeParam::stages);
}

TEST(FixedStepIntegrator, ARefusedRightHandSideIsAStatus) {
  OscillatorOde ode;
  ode.refuse = true;
  FixedStepIntegrator<Rk4> integrator(ode, 1e-3);
  double y[2] = {1.0, 0.0};
  const IntegrationStatus s = integrator.advance(0.0, 1.0, y);
  EXPECT_EQ(s.code, IntegrationStatus::Code::rhs_failure);
  EXPECT_EQ(integrator.steps(), 0);
  EXPECT_EQ(y[0], 1.0);  // the last state reached: the initial one
  EXPECT_EQ(y[1], 0.0);
}

TEST(IntegratorRegistry, ListsTheBuiltInsInTheirOrder) {
  const std::vector<std::string> names = integrator_names();
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
            (std::vector<std::string>{"euler", "semi_implicit_euler", "rk4", "cvode", "arkode"}));
  EXPECT_EQ(find_integrator("rk5"), nullptr);
}

TEST(IntegratorRegistry, EveryBuiltInAdvancesTheOscillatorWithItsDefaults) {
  for (const char* name : {"euler", "semi_implicit_euler", "rk4", "cvode", "arkode"}) {
    SCOPED_TRACE(name);
    const IntegratorEntry* e = find_integrator(name);
    ASSERT_NE(e, nullptr);
    OscillatorOde ode;
    const auto integrator = e->make(e->default_params(), ode);
    double y[2] = {1.0, 0.0};
    ASSERT_TRUE(integrator->advance(0.0, 1.0, y).ok());
    EXPECT_NEAR(y[0], std::cos(2.0), 2e-3);  // exact: cos 2t (Euler at h = 1e-4: ~1e-3)
    EXPECT_GT(integrator->rhs_evaluations(), 0);
  }
}

TEST(IntegratorParams, TheLibraryDefaultsAreTheDescriptorDefaults) {
  // docs/descriptor.md: step 1e-4; cvode adams, rtol 1e-8, atol 1e-10, max_steps 10000;
  // arkode ARKODE_DORMAND_PRINCE_7_4_5, adaptive unless a step is given.
  EXPECT_EQ(FixedStepParams{}.step, 1e-4);
  const CvodeIntegrator::Settings cs = CvodeParams{}.settings(), cd;
  EXPECT_EQ(cd.method, CvodeIntegrator::Settings::Method::adams);
  EXPECT_EQ(cs.method, cd.method);
  EXPECT_EQ(cs.rtol, 1e-8);
  EXPECT_EQ(cs.atol, std::vector<double>{1e-10});
  EXPECT_EQ(cs.rtol, cd.rtol);
  EXPECT_EQ(cs.atol, cd.atol);
  EXPECT_EQ(cd.max_steps, 10000);
  EXPECT_EQ(cs.max_steps, cd.max_steps);
  const ArkodeIntegrator::Settings as = ArkodeParams{}.settings(), ad;
  EXPECT_EQ(ad.table, "ARKODE_DORMAND_PRINCE_7_4_5");
  EXPECT_EQ(as.table, ad.table);
  EXPECT_EQ(as.fixed_step, 0.0);
  EXPECT_EQ(as.rtol, ad.rtol);
  EXPECT_EQ(as.atol, ad.atol);
  EXPECT_EQ(ad.max_steps, 10000);
  EXPECT_EQ(as.max_steps, ad.max_steps);
  EXPECT_EQ(IntegratorConfig{}, IntegratorConfig::of("euler", FixedStepParams{}));
}
