#include <sgfpt/integrators/sundials_integrator.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <sgfpt/integrators/sundials_support.hpp>

namespace sgfpt {
namespace integrators::detail {

SundialsCore::SundialsCore(OdeSystem& system, const char* name)
    : who(name), bridge(system), context(make_context()) {
  y = make_serial_vector(bridge.dimension(), context.get());
}

void SundialsCore::require_forward(double t_target, const char* what) const {
  if (!initialized) throw std::logic_error(std::string(who) + "::" + what + " before reset()");
  if (!(t_target >= t) || !std::isfinite(t_target)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << who << "::" << what << ": target time " << t_target
        << " is not a finite time at or after the current time " << t;
    throw std::invalid_argument(msg.str());
  }
}

IntegrationStatus SundialsCore::solve(double tout, double* y_out, Task task) {
  bridge.begin_call();
  double t_reached = t;
  const int flag = evolve(tout, &t_reached, task);
  bridge.rethrow_pending();
  copy_to(y.get(), y_out);
  t = t_reached;
  if (flag < 0) return failure_status(module(), flag, evolve_name(), t, bridge);
  return IntegrationStatus{IntegrationStatus::Code::ok, t, {}};
}

IntegrationStatus SundialsCore::stay(double* y_out) const {
  copy_to(y.get(), y_out);
  return IntegrationStatus{IntegrationStatus::Code::ok, t, {}};
}

}  // namespace integrators::detail

SundialsIntegrator::SundialsIntegrator(std::unique_ptr<integrators::detail::SundialsCore> core)
    : core_(std::move(core)) {}
SundialsIntegrator::~SundialsIntegrator() = default;
SundialsIntegrator::SundialsIntegrator(SundialsIntegrator&&) noexcept = default;
SundialsIntegrator& SundialsIntegrator::operator=(SundialsIntegrator&&) noexcept = default;

void SundialsIntegrator::reset(double t0, const double* y0) {
  auto& m = *core_;
  if (!std::isfinite(t0)) throw std::invalid_argument(std::string(m.who) + "::reset: t0 not finite");
  if (m.initialized) m.steps_before_reinit += m.sundials_steps();
  integrators::detail::copy_from(m.y.get(), y0);
  m.reinit(t0);
  m.t = t0;
  m.initialized = true;
}

IntegrationStatus SundialsIntegrator::advance_to(double t_stop, double* y_out) {
  auto& m = *core_;
  m.require_forward(t_stop, "advance_to");
  if (t_stop == m.t) return m.stay(y_out);
  m.stop_at(t_stop);
  IntegrationStatus status = m.solve(t_stop, y_out, integrators::detail::SundialsCore::Task::normal);
  if (status.ok()) {
    m.t = status.t = t_stop;  // the stop-time return: y is y(t_stop) exactly
    m.stop_time_pending = false;
  }
  return status;
}

IntegrationStatus SundialsIntegrator::interpolate_to(double t_out, double* y_out) {
  auto& m = *core_;
  m.require_forward(t_out, "interpolate_to");
  if (t_out == m.t) return m.stay(y_out);
  if (m.stop_time_pending) {  // SUNDIALS 6.4 cannot clear a stop time: move it to infinity
    m.set_stop_time(std::numeric_limits<double>::infinity());
    m.stop_time_pending = false;
  }
  return m.solve(t_out, y_out, integrators::detail::SundialsCore::Task::normal);
}

IntegrationStatus SundialsIntegrator::step_once(double t_stop, double* y_out) {
  auto& m = *core_;
  m.require_forward(t_stop, "step_once");
  if (t_stop == m.t) return m.stay(y_out);
  m.stop_at(t_stop);
  IntegrationStatus status =
      m.solve(t_stop, y_out, integrators::detail::SundialsCore::Task::one_step);
  if (status.ok() && status.t == t_stop) m.stop_time_pending = false;
  return status;
}

IntegrationStatus SundialsIntegrator::advance(double t0, double t1, double* x) {
  reset(t0, x);
  return advance_to(t1, x);
}

double SundialsIntegrator::time() const noexcept { return core_->t; }
int SundialsIntegrator::dimension() const noexcept { return core_->bridge.dimension(); }

long SundialsIntegrator::steps() const {
  return core_->steps_before_reinit + (core_->initialized ? core_->sundials_steps() : 0);
}

long SundialsIntegrator::rhs_evaluations() const { return core_->bridge.rhs_calls(); }

}  // namespace sgfpt
