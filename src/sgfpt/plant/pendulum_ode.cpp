#include "sgfpt/plant/pendulum_ode.hpp"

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

SundialsStepper::SundialsStepper(const IntegratorConfig& c, const PlantParams& p)
    : ode_(std::make_unique<PendulumRhs>(p)), integrator_(make_sundials_integrator(c, *ode_)) {}

bool SundialsStepper::advance(const Vec2& Q, double t0, double t1, Vec4& x, std::string& message) {
  ode_->Q = Q;
  return std::visit([&](auto& integrator) {
    integrator.reset(t0, x.data());
    const IntegrationStatus s = integrator.advance_to(t1, x.data());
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
