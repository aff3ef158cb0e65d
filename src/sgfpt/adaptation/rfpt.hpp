// Tar's Robust Fixed Point Transformation, for comparison (SPEC 4.3).
#pragma once

#include <cmath>

#include "sgfpt/config.hpp"
#include "sgfpt/plant/pendulum.hpp"

namespace sgfpt {

class RfptDeformation {
 public:
  explicit RfptDeformation(const AdaptationConfig& c)
      : K_(c.rfpt_K), B_(c.rfpt_B), A_(c.A), eps_(c.threshold) {}

  Vec2 deformed_acceleration(const Vec2& r_prev, const Vec2& f_prev, const Vec2& desired) const {
    const Vec2 h = f_prev - desired;
    const double norm = h.norm();
    if (!(norm > eps_)) return r_prev;
    const double Bf = B_ * std::tanh(A_ * norm);
    return (1.0 + Bf) * r_prev + Bf * K_ * h / norm;
  }

 private:
  double K_, B_, A_, eps_;
};

}  // namespace sgfpt
