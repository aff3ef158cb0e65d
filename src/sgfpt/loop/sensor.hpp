/// @file
/// What the controller receives (docs/model.md §17.2): the true state and response plus seeded
/// Gaussian noise, delayed by d control cycles.
#pragma once

#include <vector>

#include <sgfpt/loop/loop_config.hpp>
#include <sgfpt/loop/noise.hpp>
#include <sgfpt/types.hpp>

namespace sgfpt {

/// The sensors of N joints: noisy samples kept in rings of d + 1 (no allocation per cycle).
template <int N>
class Sensor {
 public:
  /// Sensors c for a run that starts at the true, noise-free state (q0, dq0).
  Sensor(const SensorConfig& c, const Vec<N>& q0, const Vec<N>& dq0)
      : seed_(c.seed), delay_(c.delay), q0_(q0), dq0_(dq0),
        sigma_q_(sigmas(c.sigma_q)), sigma_dq_(sigmas(c.sigma_dq)), sigma_ddq_(sigmas(c.sigma_ddq)),
        q_(static_cast<std::size_t>(c.delay + 1)), dq_(q_.size()), f_(q_.size()) {}

  /// Cycle k's true q, dq in; the received q̃_{k−d}, dq̃_{k−d} out (the noise-free initial
  /// state while k − d < 0). Eq. 17.2: q̃_k = q_k + σ_q ∘ ν(k, j), dq̃_k = dq_k + σ_dq ∘ ν(k, n + j).
  void measure(long k, const Vec<N>& q, const Vec<N>& dq, Vec<N>& q_in, Vec<N>& dq_in) {
    Vec<N>& qs = q_[slot(k)];
    Vec<N>& dqs = dq_[slot(k)];
    qs = q;
    dqs = dq;
    for (int j = 0; j < N; ++j) {
      if (sigma_q_[j] != 0.0) qs[j] = q[j] + sigma_q_[j] * sensor_noise(seed_, k, j, N);
      if (sigma_dq_[j] != 0.0) dqs[j] = dq[j] + sigma_dq_[j] * sensor_noise(seed_, k, N + j, N);
    }
    if (k - delay_ < 0) {
      q_in = q0_;
      dq_in = dq0_;
    } else {
      q_in = q_[slot(k - delay_)];
      dq_in = dq_[slot(k - delay_)];
    }
  }
  /// Records the response f_k of cycle k: f̃_k = f_k + σ_ddq ∘ ν(k, 2n + j).
  void observe(long k, const Vec<N>& f) {
    Vec<N>& fs = f_[slot(k)];
    fs = f;
    for (int j = 0; j < N; ++j)
      if (sigma_ddq_[j] != 0.0) fs[j] = f[j] + sigma_ddq_[j] * sensor_noise(seed_, k, 2 * N + j, N);
  }
  /// The response received at cycle k > d: f̃_{k−1−d}.
  const Vec<N>& response(long k) const { return f_[slot(k - 1 - delay_)]; }
  /// d.
  long delay() const { return delay_; }

 private:
  static Vec<N> sigmas(const std::vector<double>& s) {
    Vec<N> v = Vec<N>::Zero();
    for (int j = 0; j < N && static_cast<std::size_t>(j) < s.size(); ++j) v[j] = s[static_cast<std::size_t>(j)];
    return v;
  }
  std::size_t slot(long k) const { return static_cast<std::size_t>(k % (delay_ + 1)); }

  std::uint64_t seed_;
  long delay_;
  Vec<N> q0_, dq0_, sigma_q_, sigma_dq_, sigma_ddq_;
  std::vector<Vec<N>> q_, dq_, f_;
};

/// The sensors change nothing: no delay and every σ zero (the loop then skips them).
inline bool sensor_is_ideal(const SensorConfig& c) {
  const auto zero = [](const std::vector<double>& s) {
    for (double x : s) if (x != 0.0) return false;
    return true;
  };
  return c.delay == 0 && zero(c.sigma_q) && zero(c.sigma_dq) && zero(c.sigma_ddq);
}

}  // namespace sgfpt
