// The pendulum under a held input as a generic ODE system, for the SUNDIALS integrators, and a
// stepper that integrates one control period with them: stop at t_{k+1}, re-initialise at t_k
// because the input jumps there (zero-order hold the cvDisc_dns way).
#pragma once

#include <memory>
#include <string>
#include <variant>

#include "integrators/arkode.hpp"
#include "integrators/cvode.hpp"
#include "integrators/ode_system.hpp"
#include "sgfpt/config.hpp"
#include "sgfpt/plant/pendulum.hpp"

namespace sgfpt {

class PendulumOde final : public OdeSystem {
 public:
  explicit PendulumOde(const PlantParams& p) : params_(p) {}
  int dimension() const override { return 4; }
  bool rhs(double, const double* y, double* ydot) override {
    const Vec2 a = pendulum_acceleration(params_, y[0], y[2], y[3], Q, singular);
    ydot[0] = y[2]; ydot[1] = y[3]; ydot[2] = a[0]; ydot[3] = a[1];
    return !singular;  // singular H: stop the integrator, the run reports it
  }

  Vec2 Q = Vec2::Zero();
  bool singular = false;

 private:
  PlantParams params_;
};

// A CVODE or ARKODE integrator of any ODE system, configured by the descriptor's settings.
std::variant<CvodeIntegrator, ArkodeIntegrator> make_sundials_integrator(const IntegratorConfig& c,
                                                                         OdeSystem& ode);

class SundialsStepper {
 public:
  SundialsStepper(const IntegratorConfig& c, const PlantParams& p);

  // Integrates x from t0 to t1 under the held Q. Returns false with a message on failure
  // (the ODE's `singular` flag tells whether the plant was singular).
  bool advance(const Vec2& Q, double t0, double t1, Vec4& x, std::string& message);
  bool singular() const { return ode_->singular; }
  long steps() const;
  long rhs_evaluations() const;

 private:
  std::unique_ptr<PendulumOde> ode_;  // stable address: the integrator keeps a reference
  std::variant<CvodeIntegrator, ArkodeIntegrator> integrator_;
};

}  // namespace sgfpt
