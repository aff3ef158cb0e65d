// SUNDIALS ARKODE ERKStep with a named explicit Butcher table over a generic OdeSystem
// (SPEC 8, `arkode`): adaptive (rtol/atol, needs a table with an embedding) or fixed step.
// Tables that SUNDIALS 6.4's ERKStep mishandles (ErkTableInfo::mishandled_by_erkstep) run
// on ARKStep in purely explicit mode: the same method, computed correctly (s right-hand
// sides per step, where ERKStep wrongly skipped one).
//
// Same zero-order-hold protocol and threading rule as CvodeIntegrator: change the held input,
// reset(t_k, y_k) (ERKStepReInit), advance_to(t_{k+1}) (stop time, lands exactly on it).
// With a fixed step h, an interval that is not a multiple of h ends with one shortened step.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <sgfpt/integrators/erk_tables.hpp>
#include <sgfpt/integrators/integration_status.hpp>
#include <sgfpt/integrators/ode_system.hpp>

namespace sgfpt {

class ArkodeIntegrator final {
 public:
  using Status = IntegrationStatus;

  struct Settings {
    std::string table = "ARKODE_DORMAND_PRINCE_7_4_5";
    double fixed_step = 0.0;          // > 0: fixed step h; 0: adaptive with rtol/atol
    double rtol = 1e-8;               // > 0 (ignored with a fixed step)
    std::vector<double> atol{1e-10};  // 1 or n components, > 0 (ignored with a fixed step)
    long max_steps = 500;             // internal steps per advance_to call (SUNDIALS' mxstep)
  };

  // Keeps a reference to system: it must outlive the integrator. Throws
  // std::invalid_argument for bad settings (unknown table, adaptive without an embedding, …).
  ArkodeIntegrator(OdeSystem& system, Settings settings);
  ~ArkodeIntegrator();
  ArkodeIntegrator(ArkodeIntegrator&&) noexcept;
  ArkodeIntegrator& operator=(ArkodeIntegrator&&) noexcept;
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  // Start (again) from y(t0) = y0 (ERKStepReInit; table, step and tolerances are kept).
  void reset(double t0, const double* y0);

  // Integrate to exactly t_stop (>= time()); y_out = y(t_stop). On failure y_out holds the
  // state of the last successful step, and status.t is the time SUNDIALS reports: that of the
  // failed attempt (ARKODE does not report the last step's time; a post-step callback would
  // cost FSAL tables one right-hand side per step).
  IntegrationStatus advance_to(double t_stop, double* y_out);
  // Step past t_out and interpolate (ARK_NORMAL without a stop time); output only.
  IntegrationStatus interpolate_to(double t_out, double* y_out);
  // One internal step, not beyond t_stop; status.t is the time reached.
  IntegrationStatus step_once(double t_stop, double* y_out);

  double time() const noexcept;
  int dimension() const noexcept;
  const Settings& settings() const noexcept;
  const ErkTableInfo& table() const noexcept;
  int order() const noexcept { return table().order; }  // the table's q

  // Cumulative since construction, across resets.
  long steps() const;            // ERKStepGetNumSteps summed over re-inits
  long rhs_evaluations() const;  // every call of OdeSystem::rhs

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sgfpt
