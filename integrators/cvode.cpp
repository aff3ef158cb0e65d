#include <sgfpt/integrators/cvode.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <sgfpt/integrators/sundials_support.hpp>

namespace sgfpt {
namespace {

using Settings = CvodeIntegrator::Settings;

void validate(const Settings& s, int n) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.rtol)) throw std::invalid_argument("cvode: rtol must be finite and > 0");
  if (s.atol.size() != 1 && s.atol.size() != static_cast<std::size_t>(n)) {
    std::ostringstream msg;
    msg << "cvode: atol must have 1 or " << n << " components, not " << s.atol.size();
    throw std::invalid_argument(msg.str());
  }
  for (double a : s.atol)
    if (!positive(a)) throw std::invalid_argument("cvode: atol must be finite and > 0");
  if (s.max_steps <= 0) throw std::invalid_argument("cvode: max_steps must be > 0");
}

bool uses_newton(const Settings& s) {
  switch (s.iteration) {
    case Settings::Iteration::newton: return true;
    case Settings::Iteration::fixed_point: return false;
    case Settings::Iteration::automatic: return s.method == Settings::Method::bdf;
  }
  return true;
}

}  // namespace

// Members are destroyed in reverse order: the CVODE memory first, the context last.
struct CvodeIntegrator::Impl {
  Settings settings;
  integrators::detail::SystemBridge bridge;
  integrators::detail::Context context;
  integrators::detail::Vector y;  // the last returned state
  integrators::detail::Matrix matrix;
  integrators::detail::LinearSolver linear_solver;
  integrators::detail::NonlinearSolver nonlinear_solver;
  integrators::detail::CvodeMemory mem;

  long steps_before_reinit = 0;
  double t = 0.0;
  bool initialized = false;
  bool stop_time_pending = false;  // a stop time is set and was not reached (it persists)

  Impl(OdeSystem& system, Settings s)
      : settings(std::move(s)), bridge(system), context(integrators::detail::make_context()) {
    const int n = bridge.dimension();
    validate(settings, n);
    SUNContext ctx = context.get();
    y = integrators::detail::make_serial_vector(n, ctx);
    const int lmm = settings.method == Settings::Method::adams ? CV_ADAMS : CV_BDF;
    mem.reset(integrators::detail::check_created(CVodeCreate(lmm, ctx), "CVodeCreate"));
    void* m = mem.get();
    using integrators::detail::check_cvode;
    check_cvode(CVodeSetErrHandlerFn(m, &integrators::detail::SystemBridge::error_handler, &bridge),
                "CVodeSetErrHandlerFn");
    check_cvode(CVodeInit(m, &integrators::detail::SystemBridge::rhs, 0.0, y.get()), "CVodeInit");
    check_cvode(CVodeSetUserData(m, &bridge), "CVodeSetUserData");
    if (settings.atol.size() == 1) {
      check_cvode(CVodeSStolerances(m, settings.rtol, settings.atol[0]), "CVodeSStolerances");
    } else {
      integrators::detail::Vector abstol = integrators::detail::make_serial_vector(n, ctx);
      integrators::detail::copy_from(abstol.get(), settings.atol.data());
      check_cvode(CVodeSVtolerances(m, settings.rtol, abstol.get()), "CVodeSVtolerances");
    }
    check_cvode(CVodeSetMaxNumSteps(m, settings.max_steps), "CVodeSetMaxNumSteps");
    if (uses_newton(settings)) {
      matrix = integrators::detail::make_dense_matrix(n, ctx);
      linear_solver = integrators::detail::make_dense_linear_solver(y.get(), matrix.get(), ctx);
      check_cvode(CVodeSetLinearSolver(m, linear_solver.get(), matrix.get()),
                  "CVodeSetLinearSolver");
      if (bridge.system().has_jacobian())
        check_cvode(CVodeSetJacFn(m, &integrators::detail::SystemBridge::jacobian), "CVodeSetJacFn");
    } else {
      nonlinear_solver = integrators::detail::make_fixed_point_solver(y.get(), ctx);
      check_cvode(CVodeSetNonlinearSolver(m, nonlinear_solver.get()),
                  "CVodeSetNonlinearSolver");
    }
  }

  long sundials_steps() const {
    long n = 0;
    integrators::detail::check_cvode(CVodeGetNumSteps(mem.get(), &n), "CVodeGetNumSteps");
    return n;
  }

  void require_initialized(const char* what) const {
    if (!initialized)
      throw std::logic_error(std::string("CvodeIntegrator::") + what + " before reset()");
  }

  void require_forward(double t_target, const char* what) const {
    require_initialized(what);
    if (!(t_target >= t) || !std::isfinite(t_target)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "CvodeIntegrator::" << what << ": target time " << t_target
          << " is not a finite time at or after the current time " << t;
      throw std::invalid_argument(msg.str());
    }
  }

  IntegrationStatus solve(double tout, double* y_out, int task) {
    bridge.begin_call();
    double t_reached = t;
    const int flag = CVode(mem.get(), tout, y.get(), &t_reached, task);
    bridge.rethrow_pending();
    integrators::detail::copy_to(y.get(), y_out);
    t = t_reached;
    if (flag < 0) return integrators::detail::failure_status(integrators::detail::Module::cvode, flag, "CVode", t, bridge);
    return IntegrationStatus{IntegrationStatus::Code::ok, t, {}};
  }

  IntegrationStatus stay(double* y_out) const {
    integrators::detail::copy_to(y.get(), y_out);
    return IntegrationStatus{IntegrationStatus::Code::ok, t, {}};
  }

  void set_stop_time(double t_stop) {
    integrators::detail::check_cvode(CVodeSetStopTime(mem.get(), t_stop), "CVodeSetStopTime");
    stop_time_pending = true;
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, Settings settings)
    : impl_(std::make_unique<Impl>(system, std::move(settings))) {}
CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::reset(double t0, const double* y0) {
  Impl& m = *impl_;
  if (!std::isfinite(t0)) throw std::invalid_argument("CvodeIntegrator::reset: t0 not finite");
  if (m.initialized) m.steps_before_reinit += m.sundials_steps();
  integrators::detail::copy_from(m.y.get(), y0);
  integrators::detail::check_cvode(CVodeReInit(m.mem.get(), t0, m.y.get()), "CVodeReInit");
  m.t = t0;
  m.initialized = true;
}

IntegrationStatus CvodeIntegrator::advance_to(double t_stop, double* y_out) {
  Impl& m = *impl_;
  m.require_forward(t_stop, "advance_to");
  if (t_stop == m.t) return m.stay(y_out);
  m.set_stop_time(t_stop);
  IntegrationStatus status = m.solve(t_stop, y_out, CV_NORMAL);
  if (status.ok()) {
    m.t = status.t = t_stop;  // CV_TSTOP_RETURN: y is y(t_stop) exactly
    m.stop_time_pending = false;
  }
  return status;
}

IntegrationStatus CvodeIntegrator::interpolate_to(double t_out, double* y_out) {
  Impl& m = *impl_;
  m.require_forward(t_out, "interpolate_to");
  if (t_out == m.t) return m.stay(y_out);
  if (m.stop_time_pending) {  // SUNDIALS 6.4 has no CVodeClearStopTime: move it to infinity
    integrators::detail::check_cvode(CVodeSetStopTime(m.mem.get(), std::numeric_limits<double>::infinity()),
                                     "CVodeSetStopTime");
    m.stop_time_pending = false;
  }
  return m.solve(t_out, y_out, CV_NORMAL);
}

IntegrationStatus CvodeIntegrator::step_once(double t_stop, double* y_out) {
  Impl& m = *impl_;
  m.require_forward(t_stop, "step_once");
  if (t_stop == m.t) return m.stay(y_out);
  m.set_stop_time(t_stop);
  IntegrationStatus status = m.solve(t_stop, y_out, CV_ONE_STEP);
  if (status.ok() && status.t == t_stop) m.stop_time_pending = false;
  return status;
}

double CvodeIntegrator::time() const noexcept { return impl_->t; }
int CvodeIntegrator::dimension() const noexcept { return impl_->bridge.dimension(); }
const CvodeIntegrator::Settings& CvodeIntegrator::settings() const noexcept {
  return impl_->settings;
}

long CvodeIntegrator::steps() const {
  return impl_->steps_before_reinit + (impl_->initialized ? impl_->sundials_steps() : 0);
}

long CvodeIntegrator::rhs_evaluations() const { return impl_->bridge.rhs_calls(); }

}  // namespace sgfpt
