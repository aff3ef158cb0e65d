// Test problems with known solutions for the SUNDIALS integrator tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <sgfpt/integrators/ode_system.hpp>

namespace sgfpt::test {

// Four decoupled components that together exercise the order conditions of a method:
//   y0' = y1, y1' = -y0         harmonic oscillator, y0 = cos t, y1 = -sin t
//   y2' = cos(t)·y2             non-autonomous,      y2 = exp(sin t)
//   y3' = -y3²/4                nonlinear,           y3 = 1/(1 + t/4)
// (the slow 1/4 keeps high-order methods in their asymptotic regime at moderate steps)
struct KnownSolution final : OdeSystem {
  static constexpr int n = 4;
  int dimension() const override { return n; }
  bool rhs(double t, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -y[0];
    ydot[2] = std::cos(t) * y[2];
    ydot[3] = -0.25 * y[3] * y[3];
    return true;
  }
  static std::array<double, n> exact(double t) {
    return {std::cos(t), -std::sin(t), std::exp(std::sin(t)), 1.0 / (1.0 + 0.25 * t)};
  }
  // max_i |y_i - exact_i(t)|
  static double error(double t, const double* y) {
    const auto e = exact(t);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(y[i] - e[static_cast<std::size_t>(i)]));
    return worst;
  }
  // max_i |y_i - exact_i| / (rtol |exact_i| + atol): <= 1 means "within tolerance".
  static double weighted_error(double t, const double* y, double rtol, double atol) {
    const auto e = exact(t);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      const double ei = e[static_cast<std::size_t>(i)];
      worst = std::max(worst, std::fabs(y[i] - ei) / (rtol * std::fabs(ei) + atol));
    }
    return worst;
  }
};

}  // namespace sgfpt::test
