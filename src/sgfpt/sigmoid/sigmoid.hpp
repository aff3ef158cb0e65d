// Sigmoid generators F of the fixed point transformation (SPEC 4.2).
#pragma once

#include "sgfpt/config.hpp"

namespace sgfpt {

// F(x) for one configured generator. Pure value type, cheap to copy.
class Sigmoid {
 public:
  explicit Sigmoid(const SigmoidConfig& config) : c_(config) {}

  // F(x). Sets in_domain = false (and returns NaN) where F is undefined, i.e. where
  // g(x) − K leaves the range of g (tanh_generated, generated).
  double operator()(double x, bool& in_domain) const;
  // dF/dx at x (only meaningful where F is defined).
  double derivative(double x) const;
  const SigmoidConfig& config() const { return c_; }

 private:
  SigmoidConfig c_;
};

}  // namespace sgfpt
