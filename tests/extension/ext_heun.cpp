// A test integrator in one file, registered by one line: Heun's method (the explicit trapezoid,
// order 2) with a fixed step: k1 = f(t, y), k2 = f(t + h, y + h k1), y ← y + h/2 (k1 + k2).
// Written against the runtime Integrator interface over any OdeSystem, so it runs every plant.
#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <sgfpt/integrator_registry.hpp>

namespace {

class HeunIntegrator final : public sgfpt::Integrator {
 public:
  HeunIntegrator(sgfpt::OdeSystem& system, double h)
      : system_(system), h_(h), n_(static_cast<std::size_t>(system.dimension())),
        k1_(n_), k2_(n_), y_(n_) {}

  sgfpt::IntegrationStatus advance(double t0, double t1, double* x) override {
    const long steps = std::lround((t1 - t0) / h_);
    for (long s = 0; s < steps; ++s) {
      const double t = t0 + static_cast<double>(s) * h_;
      if (!f(t, x, k1_.data())) return failed(t);
      for (std::size_t i = 0; i < n_; ++i) y_[i] = x[i] + h_ * k1_[i];
      if (!f(t + h_, y_.data(), k2_.data())) return failed(t);
      for (std::size_t i = 0; i < n_; ++i) x[i] += 0.5 * h_ * (k1_[i] + k2_[i]);
      ++steps_;
    }
    return {sgfpt::IntegrationStatus::Code::ok, t1, {}};
  }
  long steps() const override { return steps_; }
  long rhs_evaluations() const override { return evaluations_; }

 private:
  bool f(double t, const double* y, double* ydot) {
    ++evaluations_;
    return system_.rhs(t, y, ydot);
  }
  sgfpt::IntegrationStatus failed(double t) const {
    return {sgfpt::IntegrationStatus::Code::rhs_failure, t, "test_heun: the right-hand side failed"};
  }

  sgfpt::OdeSystem& system_;
  double h_;
  std::size_t n_;
  std::vector<double> k1_, k2_, y_;
  long steps_ = 0, evaluations_ = 0;
};

struct Heun {
  static constexpr std::string_view name = "test_heun";
  struct Params {
    double step = 1e-4;  // must divide the controller period (the registry's "step" key)
    void fields(sgfpt::FieldVisitor& v) { v.number("step", step, sgfpt::positive); }
    bool operator==(const Params&) const = default;
  };
  static double rhs_per_step(const Params&) { return 2; }
  static std::unique_ptr<sgfpt::Integrator> make(const Params& p, sgfpt::OdeSystem& system) {
    return std::make_unique<HeunIntegrator>(system, p.step);
  }
};

}  // namespace

SGFPT_REGISTER_INTEGRATOR(Heun);
