#include <sgfpt/integrators/cvode.hpp>

#include <cmath>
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

using integrators::detail::check_cvode;
using Task = integrators::detail::SundialsCore::Task;

// The CVODE memory and solvers, created after (and so freed before) the base's context.
struct CvodeCore final : integrators::detail::SundialsCore {
  Settings settings;
  integrators::detail::Matrix matrix;
  integrators::detail::LinearSolver linear_solver;
  integrators::detail::NonlinearSolver nonlinear_solver;
  integrators::detail::CvodeMemory mem;

  CvodeCore(OdeSystem& system, Settings s)
      : SundialsCore(system, "CvodeIntegrator"), settings(std::move(s)) {
    const int n = bridge.dimension();
    validate(settings, n);
    SUNContext ctx = context.get();
    const int lmm = settings.method == Settings::Method::adams ? CV_ADAMS : CV_BDF;
    mem.reset(integrators::detail::check_created(CVodeCreate(lmm, ctx), "CVodeCreate"));
    void* m = mem.get();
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

  void reinit(double t0) override {
    check_cvode(CVodeReInit(mem.get(), t0, y.get()), "CVodeReInit");
  }
  void set_stop_time(double t_stop) override {
    check_cvode(CVodeSetStopTime(mem.get(), t_stop), "CVodeSetStopTime");
  }
  int evolve(double tout, double* t_reached, Task task) override {
    return CVode(mem.get(), tout, y.get(), t_reached, task == Task::one_step ? CV_ONE_STEP : CV_NORMAL);
  }
  long sundials_steps() const override {
    long n = 0;
    check_cvode(CVodeGetNumSteps(mem.get(), &n), "CVodeGetNumSteps");
    return n;
  }
  integrators::detail::Module module() const noexcept override {
    return integrators::detail::Module::cvode;
  }
  const char* evolve_name() const noexcept override { return "CVode"; }
};

}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, Settings settings)
    : SundialsIntegrator(std::make_unique<CvodeCore>(system, std::move(settings))) {}

const CvodeIntegrator::Settings& CvodeIntegrator::settings() const noexcept {
  return static_cast<const CvodeCore&>(*core_).settings;
}

}  // namespace sgfpt
