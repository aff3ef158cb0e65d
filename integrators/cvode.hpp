// SUNDIALS CVODE (Adams or BDF) over a generic OdeSystem (SPEC 8, `cvode`).
//
// Zero-order hold the SUNDIALS way (cvDisc_dns): the caller changes the held input in its
// OdeSystem between calls, then reset(t_k, y_k) (CVodeReInit) and advance_to(t_{k+1}),
// which stops exactly at t_{k+1} (CVodeSetStopTime) instead of stepping past it.
//
// One SUNContext per object; use an object from one thread at a time (see sundials_support.hpp).
// No SUNDIALS header leaks from here.
#pragma once

#include <memory>
#include <vector>

#include <sgfpt/integrators/integration_status.hpp>
#include <sgfpt/integrators/ode_system.hpp>

namespace sgfpt {

class CvodeIntegrator final {
 public:
  using Status = IntegrationStatus;

  struct Settings {
    enum class Method { adams, bdf };
    // Nonlinear solver. automatic: fixed-point (functional) iteration for Adams — the classic
    // non-stiff setup, no Jacobian — and Newton with the dense linear solver for BDF.
    enum class Iteration { automatic, newton, fixed_point };

    Method method = Method::bdf;
    Iteration iteration = Iteration::automatic;
    double rtol = 1e-8;              // > 0
    std::vector<double> atol{1e-10}; // one value for every component, or one per component; > 0
    long max_steps = 500;            // internal steps per advance_to call (SUNDIALS' mxstep)
  };

  // Keeps a reference to system: it must outlive the integrator. Throws
  // std::invalid_argument for bad settings, integrators::detail::SundialsError if SUNDIALS refuses.
  CvodeIntegrator(OdeSystem& system, Settings settings);
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Start (again) from y(t0) = y0[0..n): CVodeReInit. Required before the first advance.
  // Forgets the step-size and order history; keeps the settings and the counters.
  void reset(double t0, const double* y0);

  // Integrate to exactly t_stop (>= time()) and write y(t_stop) into y_out[0..n).
  // On failure, y_out holds the last state reached and status.t its time; the integrator
  // may be continued, but normally the run ends there.
  IntegrationStatus advance_to(double t_stop, double* y_out);

  // Integrate past t_out and interpolate y(t_out) (CV_NORMAL without a stop time), as
  // SUNDIALS' cvRoberts_dns does for output. For smooth problems only, never across an
  // input change; do not mix with advance_to without a reset in between.
  IntegrationStatus interpolate_to(double t_out, double* y_out);

  // Take one internal step, not beyond t_stop (CV_ONE_STEP with a stop time), as
  // cvDisc_dns does. status.t is the time reached (== t_stop exactly once reached).
  IntegrationStatus step_once(double t_stop, double* y_out);

  double time() const noexcept;  // time of the last returned state
  int dimension() const noexcept;
  const Settings& settings() const noexcept;

  // Cumulative since construction, across resets (CVodeReInit zeroes SUNDIALS' own counters).
  long steps() const;            // internal steps (CVodeGetNumSteps summed over re-inits)
  long rhs_evaluations() const;  // every call of OdeSystem::rhs, Jacobian quotients included

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sgfpt
