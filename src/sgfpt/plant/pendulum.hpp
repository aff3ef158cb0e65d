// The 2-DoF pendulum of paper eq. 9 (SPEC 1): H(q) ddq + h(q, dq) = Q.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "integrators/ode_system.hpp"
#include "sgfpt/config.hpp"

namespace sgfpt {

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Vector4d;  // state (q1, q2, dq1, dq2)

inline constexpr double kSingularSine = 1e-9;  // SPEC 1: |sin q1| below this is singular

// h(q, dq) of eq. 9a for parameters (m, L, g) and the given sine/cosine of q1.
inline Vec2 pendulum_h(double m, double L, double g, double s, double c, double dq1, double dq2) {
  const double mL2 = m * (L * L);
  return Vec2(-mL2 * s * c * (dq2 * dq2) + m * g * L * s, 2.0 * mL2 * s * c * dq1 * dq2);
}

// ddq = H(q)⁻¹ (Q − h(q, dq)). Sets singular when |sin q1| < 1e-9 (then H is not invertible).
inline Vec2 pendulum_acceleration(const PlantParams& p, double q1, double dq1, double dq2,
                                  const Vec2& Q, bool& singular) {
  const double s = std::sin(q1), c = std::cos(q1);
  if (std::fabs(s) < kSingularSine) singular = true;
  const double mL2 = p.m * (p.L * p.L);
  const Vec2 h = pendulum_h(p.m, p.L, p.g, s, c, dq1, dq2);
  return Vec2((Q[0] - h[0]) / mL2, (Q[1] - h[1]) / (mL2 * (s * s)));
}

// The plant under a held input Q as a first-order system x' = f(x), for every integrator:
// the fixed-step ones (templates) call operator() directly, inlined, never through the
// vtable; SUNDIALS calls rhs() through the OdeSystem interface, which evaluates the same
// operator(). Records (sticky) whether any evaluation met the singular configuration.
struct PendulumRhs final : OdeSystem {
  PendulumRhs() = default;
  explicit PendulumRhs(const PlantParams& p) : params(p) {}

  PlantParams params;
  Vec2 Q = Vec2::Zero();
  bool singular = false;
  long evaluations = 0;

  Vec4 operator()(const Vec4& x) {
    ++evaluations;
    const Vec2 a = pendulum_acceleration(params, x[0], x[2], x[3], Q, singular);
    return Vec4(x[2], x[3], a[0], a[1]);
  }

  int dimension() const override { return 4; }
  bool rhs(double, const double* y, double* ydot) override {
    Eigen::Map<Vec4> out(ydot);
    out = (*this)(Vec4(Eigen::Map<const Vec4>(y)));
    return !singular;  // singular H: stop the integrator, the run reports it
  }
};

}  // namespace sgfpt
