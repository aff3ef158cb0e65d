// A stepper that integrates any plant (its PlantRhs, through the OdeSystem interface) over one
// control period with the SUNDIALS integrators: stop at t_{k+1}, re-initialise at t_k because
// the input jumps there (zero-order hold the cvDisc_dns way).
#pragma once

#include <string>
#include <variant>

#include <sgfpt/config.hpp>
#include <sgfpt/integrators/arkode.hpp>
#include <sgfpt/integrators/cvode.hpp>
#include <sgfpt/integrators/ode_system.hpp>

namespace sgfpt {

// A CVODE or ARKODE integrator of any ODE system, configured by the descriptor's settings.
std::variant<CvodeIntegrator, ArkodeIntegrator> make_sundials_integrator(const IntegratorConfig& c,
                                                                         OdeSystem& ode);

class SundialsStepper {
 public:
  // Keeps a reference to ode (which holds the input and records singularity): it must outlive
  // the stepper.
  SundialsStepper(const IntegratorConfig& c, OdeSystem& ode);

  // Integrates x[0..dimension) from t0 to t1 under the input the ODE holds. Returns false with a
  // message on failure.
  bool advance(double t0, double t1, double* x, std::string& message);
  long steps() const;
  long rhs_evaluations() const;

 private:
  std::variant<CvodeIntegrator, ArkodeIntegrator> integrator_;
};

}  // namespace sgfpt
