/// @file
/// The actuator's limits (docs/model.md §17.3, eq. 17.4): saturation, then a rate limit
/// against the previous applied torque.
#pragma once

#include <algorithm>

#include <sgfpt/loop/loop_config.hpp>
#include <sgfpt/types.hpp>

namespace sgfpt {

/// Q_k = clamp(clamp(Q_cmd, −Q_max, Q_max), Q_{k−1} − R T, Q_{k−1} + R T) for N joints.
template <int N>
class Actuator {
 public:
  /// The limits c at control period T.
  Actuator(const ActuatorConfig& c, double period)
      : saturate_(!c.saturation.empty()), rate_(!c.rate_limit.empty()) {
    for (int j = 0; j < N; ++j) {
      if (saturate_) max_[j] = c.saturation[static_cast<std::size_t>(j)];
      if (rate_) step_[j] = c.rate_limit[static_cast<std::size_t>(j)] * period;
    }
  }
  /// The applied torque of cycle k for the command Q_cmd (no rate limit at k = 0).
  Vec<N> apply(long k, const Vec<N>& command) {
    Vec<N> Q = command;
    for (int j = 0; j < N; ++j) {
      if (saturate_) Q[j] = std::min(std::max(Q[j], -max_[j]), max_[j]);
      if (rate_ && k > 0) Q[j] = std::min(std::max(Q[j], previous_[j] - step_[j]), previous_[j] + step_[j]);
    }
    previous_ = Q;
    return Q;
  }

 private:
  bool saturate_, rate_;
  Vec<N> max_ = Vec<N>::Zero(), step_ = Vec<N>::Zero(), previous_ = Vec<N>::Zero();
};

}  // namespace sgfpt
