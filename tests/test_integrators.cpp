// Convergence orders of the fixed-step integrators on x'' = −ω² x (exact: cos ωt).
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <sgfpt/integrators/convergence_order.hpp>
#include <sgfpt/integrators/euler.hpp>
#include <sgfpt/integrators/rk4.hpp>
#include <sgfpt/integrators/semi_implicit_euler.hpp>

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
