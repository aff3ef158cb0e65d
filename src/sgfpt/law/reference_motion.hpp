/// @file
/// The reference motion of the baseline laws (docs/model.md §15, eq. 15.1): dq_r, ddq_r and the
/// sliding variable s from the nominal sample and the state the controller receives.
#pragma once

#include <sgfpt/trajectory.hpp>
#include <sgfpt/types.hpp>

namespace sgfpt {

/// dq_r, ddq_r and s of eq. 15.1 for N joints.
template <int N>
struct ReferenceMotion {
  Vec<N> dq_r;   ///< dqᴺ + Λ e
  Vec<N> ddq_r;  ///< ddqᴺ + Λ ė
  Vec<N> s;      ///< dq − dq_r

  /// Eq. 15.1 at the nominal sample for the received q, dq and the law's Λ.
  static ReferenceMotion of(const NominalSample<N>& nominal, const Vec<N>& q, const Vec<N>& dq,
                            double lambda) {
    ReferenceMotion r;
    const Vec<N> e = nominal.q - q, de = nominal.dq - dq;
    r.dq_r = nominal.dq + lambda * e;
    r.ddq_r = nominal.ddq + lambda * de;
    r.s = dq - r.dq_r;
    return r;
  }
};

}  // namespace sgfpt
