#include <sgfpt/integrators/arkode.hpp>

#include <cmath>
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

using Settings = ArkodeIntegrator::Settings;
using integrators::detail::check_arkode;
using Task = integrators::detail::SundialsCore::Task;

// The ERKStep (or, for a mishandled table, explicit ARKStep) memory and the Butcher table,
// created after (and so freed before) the base's context.
struct ArkodeCore final : integrators::detail::SundialsCore {
  Settings settings;
  integrators::detail::ButcherTable butcher;
  ErkTableInfo table;
  integrators::detail::ArkodeMemory mem;
  bool ark = false;  // ARKStep (explicit only: fi = NULL) instead of ERKStep
  ARKRhsFn f = &integrators::detail::SystemBridge::rhs;

  ArkodeCore(OdeSystem& system, Settings s)
      : SundialsCore(system, "ArkodeIntegrator"),
        settings(std::move(s)),
        butcher(integrators::detail::load_erk_table(settings.table)),
        table(integrators::detail::table_info(settings.table, butcher.get())) {
    const int n = bridge.dimension();
    validate(settings, table, n);
    SUNContext ctx = context.get();
    ark = table.mishandled_by_erkstep;
    if (ark) {
      mem = integrators::detail::ArkodeMemory(
          integrators::detail::check_created(ARKStepCreate(f, nullptr, 0.0, y.get(), ctx),
                                             "ARKStepCreate"),
          integrators::detail::ArkodeMemoryDeleter{true});
    } else {
      mem = integrators::detail::ArkodeMemory(
          integrators::detail::check_created(ERKStepCreate(f, 0.0, y.get(), ctx), "ERKStepCreate"),
          integrators::detail::ArkodeMemoryDeleter{false});
    }
    ark ? configure_arkstep(n) : configure_erkstep(n);
  }

  void configure_erkstep(int n) {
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

  void reinit(double t0) override {
    void* m = mem.get();
    check_arkode(ark ? ARKStepReInit(m, f, nullptr, t0, y.get()) : ERKStepReInit(m, f, t0, y.get()),
                 "ARKStep/ERKStepReInit");
  }
  void set_stop_time(double t_stop) override {
    void* m = mem.get();
    check_arkode(ark ? ARKStepSetStopTime(m, t_stop) : ERKStepSetStopTime(m, t_stop),
                 "ARKStep/ERKStepSetStopTime");
  }
  int evolve(double tout, double* t_reached, Task task) override {
    const int itask = task == Task::one_step ? ARK_ONE_STEP : ARK_NORMAL;
    void* m = mem.get();
    return ark ? ARKStepEvolve(m, tout, y.get(), t_reached, itask)
               : ERKStepEvolve(m, tout, y.get(), t_reached, itask);
  }
  long sundials_steps() const override {
    long n = 0;
    check_arkode(ark ? ARKStepGetNumSteps(mem.get(), &n) : ERKStepGetNumSteps(mem.get(), &n),
                 "ARKStep/ERKStepGetNumSteps");
    return n;
  }
  integrators::detail::Module module() const noexcept override {
    return integrators::detail::Module::arkode;
  }
  const char* evolve_name() const noexcept override {
    return ark ? "ARKStepEvolve" : "ERKStepEvolve";
  }
};

}  // namespace

ArkodeIntegrator::ArkodeIntegrator(OdeSystem& system, Settings settings)
    : SundialsIntegrator(std::make_unique<ArkodeCore>(system, std::move(settings))) {}

const ArkodeIntegrator::Settings& ArkodeIntegrator::settings() const noexcept {
  return static_cast<const ArkodeCore&>(*core_).settings;
}
const ErkTableInfo& ArkodeIntegrator::table() const noexcept {
  return static_cast<const ArkodeCore&>(*core_).table;
}

}  // namespace sgfpt
