#include <sgfpt/integrators/arkode.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <sgfpt/integrators/erk_tables_internal.hpp>
#include <sgfpt/integrators/sundials_support.hpp>

namespace sgfpt {
namespace {

void validate(const ArkodeIntegrator::Settings& s, const ErkTableInfo& table, int n) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(s.fixed_step) && s.fixed_step >= 0.0))
    throw std::invalid_argument("arkode: fixed_step must be finite and >= 0 (0 = adaptive)");
  if (s.fixed_step == 0.0 && table.embedding_order == 0)
    throw std::invalid_argument("arkode: table " + table.name +
                                " has no embedded method; it needs a fixed step");
  if (!positive(s.rtol)) throw std::invalid_argument("arkode: rtol must be finite and > 0");
  if (s.atol.size() != 1 && s.atol.size() != static_cast<std::size_t>(n)) {
    std::ostringstream msg;
    msg << "arkode: atol must have 1 or " << n << " components, not " << s.atol.size();
    throw std::invalid_argument(msg.str());
  }
  for (double a : s.atol)
    if (!positive(a)) throw std::invalid_argument("arkode: atol must be finite and > 0");
  if (s.max_steps <= 0) throw std::invalid_argument("arkode: max_steps must be > 0");
}

// The calls that differ between ERKStep and ARKStep (explicit only: fi = NULL).
struct Stepper {
  bool ark = false;
  void* mem = nullptr;
  ARKRhsFn f = &integrators::detail::SystemBridge::rhs;

  int reinit(double t0, N_Vector y) const {
    return ark ? ARKStepReInit(mem, f, nullptr, t0, y) : ERKStepReInit(mem, f, t0, y);
  }
  int set_stop_time(double t) const {
    return ark ? ARKStepSetStopTime(mem, t) : ERKStepSetStopTime(mem, t);
  }
  int evolve(double tout, N_Vector y, double* t, int task) const {
    return ark ? ARKStepEvolve(mem, tout, y, t, task) : ERKStepEvolve(mem, tout, y, t, task);
  }
  long steps() const {
    long n = 0;
    integrators::detail::check_arkode(ark ? ARKStepGetNumSteps(mem, &n) : ERKStepGetNumSteps(mem, &n),
                                      "ARKStep/ERKStepGetNumSteps");
    return n;
  }
};

}  // namespace

// Members are destroyed in reverse order: the ARKODE memory first, the context last.
struct ArkodeIntegrator::Impl {
  Settings settings;
  integrators::detail::SystemBridge bridge;
  integrators::detail::Context context;
  integrators::detail::ButcherTable butcher;
  ErkTableInfo table;
  integrators::detail::Vector y;  // the last returned state
  integrators::detail::ArkodeMemory mem;
  Stepper stepper;

  long steps_before_reinit = 0;
  double t = 0.0;
  bool initialized = false;
  bool stop_time_pending = false;

  Impl(OdeSystem& system, Settings s)
      : settings(std::move(s)),
        bridge(system),
        context(integrators::detail::make_context()),
        butcher(integrators::detail::load_erk_table(settings.table)),
        table(integrators::detail::table_info(settings.table, butcher.get())) {
    const int n = bridge.dimension();
    validate(settings, table, n);
    SUNContext ctx = context.get();
    y = integrators::detail::make_serial_vector(n, ctx);
    stepper.ark = table.mishandled_by_erkstep;
    if (stepper.ark) {
      mem = integrators::detail::ArkodeMemory(
          integrators::detail::check_created(ARKStepCreate(stepper.f, nullptr, 0.0, y.get(), ctx),
                                             "ARKStepCreate"),
          integrators::detail::ArkodeMemoryDeleter{true});
    } else {
      mem = integrators::detail::ArkodeMemory(
          integrators::detail::check_created(ERKStepCreate(stepper.f, 0.0, y.get(), ctx), "ERKStepCreate"),
          integrators::detail::ArkodeMemoryDeleter{false});
    }
    stepper.mem = mem.get();
    stepper.ark ? configure_arkstep(n) : configure_erkstep(n);
  }

  void configure_erkstep(int n) {
    using integrators::detail::check_arkode;
    void* m = mem.get();
    check_arkode(ERKStepSetErrHandlerFn(m, &integrators::detail::SystemBridge::error_handler, &bridge),
                 "ERKStepSetErrHandlerFn");
    check_arkode(ERKStepSetUserData(m, &bridge), "ERKStepSetUserData");
    check_arkode(ERKStepSetTable(m, butcher.get()), "ERKStepSetTable");
    if (settings.atol.size() == 1) {
      check_arkode(ERKStepSStolerances(m, settings.rtol, settings.atol[0]), "ERKStepSStolerances");
    } else {
      integrators::detail::Vector abstol = integrators::detail::make_serial_vector(n, context.get());
      integrators::detail::copy_from(abstol.get(), settings.atol.data());
      check_arkode(ERKStepSVtolerances(m, settings.rtol, abstol.get()), "ERKStepSVtolerances");
    }
    check_arkode(ERKStepSetMaxNumSteps(m, settings.max_steps), "ERKStepSetMaxNumSteps");
    if (settings.fixed_step > 0.0)
      check_arkode(ERKStepSetFixedStep(m, settings.fixed_step), "ERKStepSetFixedStep");
  }

  void configure_arkstep(int n) {
    using integrators::detail::check_arkode;
    void* m = mem.get();
    check_arkode(ARKStepSetErrHandlerFn(m, &integrators::detail::SystemBridge::error_handler, &bridge),
                 "ARKStepSetErrHandlerFn");
    check_arkode(ARKStepSetUserData(m, &bridge), "ARKStepSetUserData");
    check_arkode(ARKStepSetTables(m, table.order, table.embedding_order, nullptr, butcher.get()),
                 "ARKStepSetTables");
    if (settings.atol.size() == 1) {
      check_arkode(ARKStepSStolerances(m, settings.rtol, settings.atol[0]), "ARKStepSStolerances");
    } else {
      integrators::detail::Vector abstol = integrators::detail::make_serial_vector(n, context.get());
      integrators::detail::copy_from(abstol.get(), settings.atol.data());
      check_arkode(ARKStepSVtolerances(m, settings.rtol, abstol.get()), "ARKStepSVtolerances");
    }
    check_arkode(ARKStepSetMaxNumSteps(m, settings.max_steps), "ARKStepSetMaxNumSteps");
    if (settings.fixed_step > 0.0)
      check_arkode(ARKStepSetFixedStep(m, settings.fixed_step), "ARKStepSetFixedStep");
  }

  void require_forward(double t_target, const char* what) const {
    if (!initialized)
      throw std::logic_error(std::string("ArkodeIntegrator::") + what + " before reset()");
    if (!(t_target >= t) || !std::isfinite(t_target)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "ArkodeIntegrator::" << what << ": target time " << t_target
          << " is not a finite time at or after the current time " << t;
      throw std::invalid_argument(msg.str());
    }
  }

  IntegrationStatus solve(double tout, double* y_out, int task) {
    bridge.begin_call();
    double t_reached = t;
    const int flag = stepper.evolve(tout, y.get(), &t_reached, task);
    bridge.rethrow_pending();
    integrators::detail::copy_to(y.get(), y_out);
    t = t_reached;
    if (flag < 0)
      return integrators::detail::failure_status(integrators::detail::Module::arkode, flag,
                                                 stepper.ark ? "ARKStepEvolve" : "ERKStepEvolve", t, bridge);
    return IntegrationStatus{IntegrationStatus::Code::ok, t, {}};
  }

  IntegrationStatus stay(double* y_out) const {
    integrators::detail::copy_to(y.get(), y_out);
    return IntegrationStatus{IntegrationStatus::Code::ok, t, {}};
  }

  void set_stop_time(double t_stop) {
    integrators::detail::check_arkode(stepper.set_stop_time(t_stop), "ARKStep/ERKStepSetStopTime");
    stop_time_pending = true;
  }
};

ArkodeIntegrator::ArkodeIntegrator(OdeSystem& system, Settings settings)
    : impl_(std::make_unique<Impl>(system, std::move(settings))) {}
ArkodeIntegrator::~ArkodeIntegrator() = default;
ArkodeIntegrator::ArkodeIntegrator(ArkodeIntegrator&&) noexcept = default;
ArkodeIntegrator& ArkodeIntegrator::operator=(ArkodeIntegrator&&) noexcept = default;

void ArkodeIntegrator::reset(double t0, const double* y0) {
  Impl& m = *impl_;
  if (!std::isfinite(t0)) throw std::invalid_argument("ArkodeIntegrator::reset: t0 not finite");
  if (m.initialized) m.steps_before_reinit += m.stepper.steps();
  integrators::detail::copy_from(m.y.get(), y0);
  integrators::detail::check_arkode(m.stepper.reinit(t0, m.y.get()), "ARKStep/ERKStepReInit");
  m.t = t0;
  m.initialized = true;
}

IntegrationStatus ArkodeIntegrator::advance_to(double t_stop, double* y_out) {
  Impl& m = *impl_;
  m.require_forward(t_stop, "advance_to");
  if (t_stop == m.t) return m.stay(y_out);
  m.set_stop_time(t_stop);
  IntegrationStatus status = m.solve(t_stop, y_out, ARK_NORMAL);
  if (status.ok()) {
    m.t = status.t = t_stop;  // ARK_TSTOP_RETURN: y is y(t_stop) exactly
    m.stop_time_pending = false;
  }
  return status;
}

IntegrationStatus ArkodeIntegrator::interpolate_to(double t_out, double* y_out) {
  Impl& m = *impl_;
  m.require_forward(t_out, "interpolate_to");
  if (t_out == m.t) return m.stay(y_out);
  if (m.stop_time_pending) {  // SUNDIALS 6.4 cannot clear a stop time: move it to infinity
    m.set_stop_time(std::numeric_limits<double>::infinity());
    m.stop_time_pending = false;
  }
  return m.solve(t_out, y_out, ARK_NORMAL);
}

IntegrationStatus ArkodeIntegrator::step_once(double t_stop, double* y_out) {
  Impl& m = *impl_;
  m.require_forward(t_stop, "step_once");
  if (t_stop == m.t) return m.stay(y_out);
  m.set_stop_time(t_stop);
  IntegrationStatus status = m.solve(t_stop, y_out, ARK_ONE_STEP);
  if (status.ok() && status.t == t_stop) m.stop_time_pending = false;
  return status;
}

double ArkodeIntegrator::time() const noexcept { return impl_->t; }
int ArkodeIntegrator::dimension() const noexcept { return impl_->bridge.dimension(); }
const ArkodeIntegrator::Settings& ArkodeIntegrator::settings() const noexcept {
  return impl_->settings;
}
const ErkTableInfo& ArkodeIntegrator::table() const noexcept { return impl_->table; }

long ArkodeIntegrator::steps() const {
  return impl_->steps_before_reinit + (impl_->initialized ? impl_->stepper.steps() : 0);
}

long ArkodeIntegrator::rhs_evaluations() const { return impl_->bridge.rhs_calls(); }

}  // namespace sgfpt
