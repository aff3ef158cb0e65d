/// @file
/// The disturbance torque d(t, κ) added to Q in every evaluation of the plant (docs/model.md
/// §17.1, eq. 17.1).
#pragma once

#include <cmath>
#include <vector>

#include <sgfpt/loop/loop_config.hpp>
#include <sgfpt/types.hpp>

namespace sgfpt {

/// d_j(t, κ) = o_j + Σ a sin(ω t + φ) + Σ_{k_s ≤ κ} v for N joints; steps at indices k_s.
template <int N>
class Disturbance {
 public:
  /// The disturbance of the joints' objects (N of them) at control period T.
  Disturbance(const std::vector<JointDisturbance>& joints, double period) {
    for (int j = 0; j < N; ++j) {
      const JointDisturbance& d = joints[static_cast<std::size_t>(j)];
      offset_[j] = d.offset;
      terms_[j] = d.terms;
      for (const DisturbanceStep& s : d.steps)
        steps_[j].push_back({std::lround(s.t / period), s.value});
    }
  }
  /// Eq. 17.1 at time t in the integration of step index κ (no allocation).
  Vec<N> at(double t, long kappa) const {
    Vec<N> d;
    for (int j = 0; j < N; ++j) {
      double v = offset_[j];
      for (const DisturbanceTerm& a : terms_[j]) v += a.amplitude * std::sin(a.omega * t + a.phase);
      for (const Step& s : steps_[j])
        if (s.k <= kappa) v += s.value;
      d[j] = v;
    }
    return d;
  }

 private:
  struct Step {
    long k;
    double value;
  };
  Vec<N> offset_ = Vec<N>::Zero();
  std::vector<DisturbanceTerm> terms_[N];
  std::vector<Step> steps_[N];
};

}  // namespace sgfpt
