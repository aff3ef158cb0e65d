/// @file
/// A fixed-step method (Euler, SemiImplicitEuler, Rk4, or any struct with the same static
/// `step(f, x, dt)`) as an integrator of the Integrator shape: advance over [t0, t1] in
/// round((t1 - t0) / h) steps of exactly h (the descriptor checks that h divides the period).
///  * FixedStep<M>: a template over any callable State -> State and a fixed-size state, inlined
///    (the simulation's per-plant fast path: no virtual call per substep);
///  * FixedStepIntegrator<M>: the same method over an OdeSystem of any dimension through the
///    virtual Integrator interface, so that one registration works for every plant.
/// Both treat the system as autonomous over a step (every stage sees the step's start time):
/// true of the plants under a zero-order-hold input.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <sgfpt/integrators/integrator.hpp>

namespace sgfpt {

/// The number of steps of h in [t0, t1].
inline long fixed_step_count(double t0, double t1, double h) {
  return static_cast<long>(std::llround((t1 - t0) / h));
}

/// The fixed-step method Method at step h over a callable system and a fixed-size state, inlined (the simulation's fast path).
template <class Method>
struct FixedStep {
  double h = 1e-4;  ///< the step (s)
  /// The steps per advance when every interval is one control period (the simulation's case,
  /// known once: no division per period); 0: round((t1 - t0) / h) each time.
  long steps_per_interval = 0;

  /// Returns the number of steps taken.
  template <class System, class State>
  long advance(System& f, double t0, double t1, State& x) const {
    const long n = steps_per_interval > 0 ? steps_per_interval : fixed_step_count(t0, t1, h);
    // On a local copy: the compiler cannot tell stores into the caller's x from stores into
    // the system's parameters (both doubles in memory), so it would reload those every step.
    State y = x;
    bool timed = false;
    if constexpr (requires { Method::stage_offsets; f.begin_step(t0, h, Method::stage_offsets); }) {
      // A system that depends on time (a disturbance) learns each step's start, t0 + i h.
      if constexpr (requires { f.time_dependent(); }) timed = f.time_dependent();
      else timed = true;
      for (long i = 0; timed && i < n; ++i) {
        f.begin_step(t0 + static_cast<double>(i) * h, h, Method::stage_offsets);
        Method::step(f, y, h);
      }
    }
    if (!timed)
      for (long i = 0; i < n; ++i) Method::step(f, y, h);
    x = y;
    return n;
  }
};

/// The fixed-step method Method as an Integrator over any OdeSystem (the registered kinds of FixedStepKind).
template <class Method>
class FixedStepIntegrator final : public Integrator {
 public:
  /// Keeps a reference to system: it must outlive the integrator.
  FixedStepIntegrator(OdeSystem& system, double h) : f_{&system}, h_(h) {
    if (!(std::isfinite(h) && h > 0.0))
      throw std::invalid_argument(std::string(Method::name) + ": the step must be finite and > 0");
    if (system.dimension() < 1)
      throw std::invalid_argument("OdeSystem::dimension() must be at least 1");
  }

  IntegrationStatus advance(double t0, double t1, double* x) override {
    Eigen::Map<Eigen::VectorXd> state(x, f_.system->dimension());
    Eigen::VectorXd y = state, before = state;
    const long n = fixed_step_count(t0, t1, h_);
    for (long i = 0; i < n && !f_.failed; ++i) {
      f_.t = t0 + static_cast<double>(i) * h_;
      before = y;
      Method::step(f_, y, h_);
      if (!f_.failed) ++steps_;
    }
    state = f_.failed ? before : y;  // on failure, the last state reached
    if (f_.failed) {
      f_.failed = false;
      return {IntegrationStatus::Code::rhs_failure, f_.t,
              std::string(Method::name) + ": the ODE system could not evaluate its right-hand side"};
    }
    return {IntegrationStatus::Code::ok, t1, {}};
  }
  long steps() const override { return steps_; }
  long rhs_evaluations() const override { return f_.evaluations; }

 private:
  struct Function {  // the callable the method sees
    OdeSystem* system;
    double t = 0.0;
    long evaluations = 0;
    bool failed = false;
    Eigen::VectorXd operator()(const Eigen::VectorXd& y) {
      Eigen::VectorXd ydot(y.size());
      ++evaluations;
      if (!system->rhs(t, y.data(), ydot.data())) failed = true;
      return ydot;
    }
  };
  Function f_;
  double h_;
  long steps_ = 0;
};

}  // namespace sgfpt
