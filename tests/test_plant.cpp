// Physics of the pendulum (paper eq. 9) with Q = 0: energy and the vertical angular momentum
// are conserved; checked with rk4 at a small step.
#include <cmath>

#include <gtest/gtest.h>

#include <sgfpt/integrators/rk4.hpp>
#include <sgfpt/plant/pendulum.hpp>

using namespace sgfpt;

namespace {
double energy(const PlantParams& p, const Vec4& x) {
  const double s = std::sin(x[0]);
  return 0.5 * p.m * p.L * p.L * (x[2] * x[2] + s * s * x[3] * x[3]) -
         p.m * p.g * p.L * std::cos(x[0]);
}
double angular_momentum(const PlantParams& p, const Vec4& x) {
  const double s = std::sin(x[0]);
  return p.m * p.L * p.L * s * s * x[3];
}
}  // namespace

TEST(Plant, FreeMotionConservesEnergyAndAngularMomentum) {
  PendulumRhs f;
  f.params = PlantParams{};
  Vec4 x(0.9, 0.2, 0.3, 1.1);
  const double E0 = energy(f.params, x), M0 = angular_momentum(f.params, x);
  for (int i = 0; i < 30000; ++i) Rk4::step(f, x, 1e-4);  // 3 s
  EXPECT_FALSE(f.singular);
  EXPECT_LE(std::fabs(energy(f.params, x) - E0) / std::fabs(E0), 1e-9);
  EXPECT_LE(std::fabs(angular_momentum(f.params, x) - M0) / std::fabs(M0), 1e-9);
  EXPECT_GT(std::fabs(x[0] - 0.9), 1e-2);  // it really moved
}

TEST(Plant, AccelerationSolvesEquationNine) {
  const PlantParams p{};
  const double q1 = 0.7, dq1 = -0.4, dq2 = 0.9;
  const Vec2 Q(0.3, -0.2);
  bool singular = false;
  const Vec2 a = pendulum_acceleration(p, q1, dq1, dq2, Q, singular);
  const double s = std::sin(q1), c = std::cos(q1), mL2 = p.m * p.L * p.L;
  // H ddq + h = Q, written out independently of pendulum_h.
  EXPECT_NEAR(mL2 * a[0] - mL2 * s * c * dq2 * dq2 + p.m * p.g * p.L * s, Q[0], 1e-14);
  EXPECT_NEAR(mL2 * s * s * a[1] + 2 * mL2 * s * c * dq1 * dq2, Q[1], 1e-14);
  EXPECT_FALSE(singular);
}

TEST(Plant, SingularWhereSinQ1VanishesBelowThreshold) {
  bool singular = false;
  pendulum_acceleration(PlantParams{}, 5e-10, 0, 0, Vec2::Zero(), singular);
  EXPECT_TRUE(singular);
  singular = false;
  pendulum_acceleration(PlantParams{}, 2e-9, 0, 0, Vec2::Zero(), singular);
  EXPECT_FALSE(singular);
}
