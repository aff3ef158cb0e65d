#include <sgfpt/sundials_stepper.hpp>

namespace sgfpt {

std::variant<CvodeIntegrator, ArkodeIntegrator> make_sundials_integrator(const IntegratorConfig& c,
                                                                         OdeSystem& ode) {
  if (c.kind == IntegratorKind::cvode) {
    CvodeIntegrator::Settings s;
    s.method = c.method == CvodeMethod::adams ? CvodeIntegrator::Settings::Method::adams
                                              : CvodeIntegrator::Settings::Method::bdf;
    s.rtol = c.rtol;
    s.atol = {c.atol};
    s.max_steps = c.max_steps;
    return CvodeIntegrator(ode, s);
  }
  ArkodeIntegrator::Settings s;
  s.table = c.table;
  s.fixed_step = c.fixed_step ? c.step : 0.0;
  s.rtol = c.rtol;
  s.atol = {c.atol};
  s.max_steps = c.max_steps;
  return ArkodeIntegrator(ode, s);
}

SundialsStepper::SundialsStepper(const IntegratorConfig& c, OdeSystem& ode)
    : integrator_(make_sundials_integrator(c, ode)) {}

bool SundialsStepper::advance(double t0, double t1, double* x, std::string& message) {
  return std::visit([&](auto& integrator) {
    integrator.reset(t0, x);
    const IntegrationStatus s = integrator.advance_to(t1, x);
    if (!s.ok()) message = s.message;
    return s.ok();
  }, integrator_);
}

long SundialsStepper::steps() const {
  return std::visit([](const auto& i) { return i.steps(); }, integrator_);
}
long SundialsStepper::rhs_evaluations() const {
  return std::visit([](const auto& i) { return i.rhs_evaluations(); }, integrator_);
}

}  // namespace sgfpt
