// A second test integrator in one file, registered by one line: the explicit midpoint rule with
// a number of substeps per advance instead of a step (so it has no `step` key and the registry
// treats it as an adaptive kind: no "step divides the period" check, its own step per interval).
#include <cmath>
#include <memory>
#include <string_view>
#include <vector>

#include <sgfpt/integrator_registry.hpp>

namespace {

class MidpointIntegrator final : public sgfpt::Integrator {
 public:
  MidpointIntegrator(sgfpt::OdeSystem& system, long substeps)
      : system_(system), substeps_(substeps), n_(static_cast<std::size_t>(system.dimension())),
        k_(n_), y_(n_) {}

  sgfpt::IntegrationStatus advance(double t0, double t1, double* x) override {
    const double h = (t1 - t0) / static_cast<double>(substeps_);
    for (long s = 0; s < substeps_; ++s) {
      const double t = t0 + static_cast<double>(s) * h;
      ++evaluations_;
      if (!system_.rhs(t, x, k_.data())) return failed(t);
      for (std::size_t i = 0; i < n_; ++i) y_[i] = x[i] + 0.5 * h * k_[i];
      ++evaluations_;
      if (!system_.rhs(t + 0.5 * h, y_.data(), k_.data())) return failed(t);
      for (std::size_t i = 0; i < n_; ++i) x[i] += h * k_[i];
      ++steps_;
    }
    return {sgfpt::IntegrationStatus::Code::ok, t1, {}};
  }
  long steps() const override { return steps_; }
  long rhs_evaluations() const override { return evaluations_; }

 private:
  sgfpt::IntegrationStatus failed(double t) const {
    return {sgfpt::IntegrationStatus::Code::rhs_failure, t, "test_midpoint: the right-hand side failed"};
  }

  sgfpt::OdeSystem& system_;
  long substeps_;
  std::size_t n_;
  std::vector<double> k_, y_;
  long steps_ = 0, evaluations_ = 0;
};

struct Midpoint {
  static constexpr std::string_view name = "test_midpoint";
  struct Params {
    long substeps = 8;  // per control period
    void fields(sgfpt::FieldVisitor& v) { v.integer("substeps", substeps, sgfpt::at_least(1)); }
    bool operator==(const Params&) const = default;
  };
  static std::unique_ptr<sgfpt::Integrator> make(const Params& p, sgfpt::OdeSystem& system) {
    return std::make_unique<MidpointIntegrator>(system, p.substeps);
  }
};

}  // namespace

SGFPT_REGISTER_INTEGRATOR(Midpoint);
