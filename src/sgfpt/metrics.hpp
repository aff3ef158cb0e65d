// Tracking-error metrics over the control instants t_k >= from (SPEC 10).
#pragma once

#include <cmath>

#include "sgfpt/plant/pendulum.hpp"

namespace sgfpt {

class TrackingMetrics {
 public:
  explicit TrackingMetrics(double from) : from_(from) {}

  void add(double t, const Vec2& error) {
    if (!(t >= from_)) return;
    max_abs_ = max_abs_.cwiseMax(error.cwiseAbs());
    sum_sq_ += error.cwiseProduct(error);
    ++count_;
  }
  long count() const { return count_; }
  Vec2 max_abs() const { return max_abs_; }
  Vec2 rms() const {
    return count_ ? Vec2((sum_sq_ / static_cast<double>(count_)).cwiseSqrt()) : Vec2::Zero();
  }

 private:
  double from_;
  Vec2 max_abs_ = Vec2::Zero(), sum_sq_ = Vec2::Zero();
  long count_ = 0;
};

}  // namespace sgfpt
