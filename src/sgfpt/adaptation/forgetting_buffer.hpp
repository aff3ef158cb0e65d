// Tuning of 𝔄 = diag(α) by a forgetting buffer of the deformation's increments (SPEC 4.4 [R];
// paper: fluctuations "revealed as a negative content in a forgetting buffer").
#pragma once

#include <algorithm>

#include "sgfpt/config.hpp"
#include "sgfpt/plant/pendulum.hpp"

namespace sgfpt {

class ForgettingBufferTuner {
 public:
  ForgettingBufferTuner(const TunerConfig& c, const std::array<double, 2>& initial_alpha)
      : c_(c), alpha_(initial_alpha[0], initial_alpha[1]),
        alpha_max_(c.alpha_max[0], c.alpha_max[1]), on_(c.kind == TunerKind::forgetting_buffer) {}

  // Called once per cycle k with r_k and r_{k−1}; the new α applies from cycle k+1 on.
  void update(long k, const Vec2& r, const Vec2& r_prev) {
    if (!on_ || k < 1) return;
    const Vec2 d = r - r_prev;
    if (k >= 2) {
      for (int j = 0; j < 2; ++j) {
        buffer_[j] = c_.beta * buffer_[j] + d[j] * d_prev_[j];
        alpha_[j] = buffer_[j] < 0.0 ? std::max(c_.alpha_min, c_.decrease * alpha_[j])
                                     : std::min(alpha_max_[j], c_.increase * alpha_[j]);
      }
    }
    d_prev_ = d;
  }

  const Vec2& alpha() const { return alpha_; }
  const Vec2& buffer() const { return buffer_; }

 private:
  TunerConfig c_;
  Vec2 alpha_, alpha_max_;
  Vec2 buffer_ = Vec2::Zero(), d_prev_ = Vec2::Zero();
  bool on_;
};

}  // namespace sgfpt
