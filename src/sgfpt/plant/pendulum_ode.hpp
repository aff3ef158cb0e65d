// A stepper that integrates the pendulum (PendulumRhs, through its OdeSystem interface) over one
// control period with the SUNDIALS integrators: stop at t_{k+1}, re-initialise at t_k because
// the input jumps there (zero-order hold the cvDisc_dns way).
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
  std::unique_ptr<PendulumRhs> ode_;  // stable address: the integrator keeps a reference
  std::variant<CvodeIntegrator, ArkodeIntegrator> integrator_;
};

}  // namespace sgfpt
