// Sigmoid Generated Fixed Point Transformation: the adaptive deformation (SPEC 4.1).
#pragma once

#include <cmath>

#include "sgfpt/config.hpp"
#include "sgfpt/plant/pendulum.hpp"
#include "sgfpt/sigmoid/sigmoid.hpp"

namespace sgfpt {

class SgfptDeformation {
 public:
  // x_star is the contractive fixed point of F (computed once, SPEC 4.2).
  SgfptDeformation(const AdaptationConfig& c, double x_star)
      : F_(c.sigmoid), A_(c.A), eps_(c.threshold), x_star_(x_star), mode_(c.mode) {}

  // r_k from r_{k−1}, the observed response f_{k−1}, ddqDes_k and the scaling diag(α).
  // in_domain = false when F is undefined at its argument.
  Vec2 deformed_acceleration(const Vec2& r_prev, const Vec2& f_prev, const Vec2& desired,
                             const Vec2& alpha, bool& in_domain) const {
    const Vec2 h = f_prev - desired;  // response error, eq. 5
    in_domain = true;
    if (mode_ == DeformationMode::siso) {  // eq. 3 per component
      Vec2 r;
      for (int j = 0; j < 2; ++j) {
        bool ok = true;
        r[j] = F_(A_ * alpha[j] * h[j] + x_star_, ok) + r_prev[j] - x_star_;
        in_domain = in_domain && ok;
      }
      return r;
    }
    const Vec2 v = alpha.cwiseProduct(h);  // 𝔄 h
    const double norm = v.norm();
    if (!(norm > eps_)) return r_prev;
    const double step = F_(A_ * norm + x_star_, in_domain) - x_star_;  // eq. 6
    return r_prev + step * v / norm;
  }

 private:
  Sigmoid F_;
  double A_, eps_, x_star_;
  DeformationMode mode_;
};

}  // namespace sgfpt
