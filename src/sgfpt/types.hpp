/// @file
/// Fixed-size vectors of the core, sized by the plant's joint count n (a compile-time constant).
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace sgfpt {

/// Per-joint quantities (q, dq, Q, …) of n joints, over the scalar T (double; a SIMD batch or an
/// automatic-differentiation scalar later).
template <int N, class T = double>
using Vec = Eigen::Matrix<T, N, 1>;
/// n × n matrices over T (the inertia matrix, the Jacobians).
template <int N, class T = double>
using Mat = Eigen::Matrix<T, N, N>;

using Vec2 = Vec<2>;  ///< the pendulum's per-joint vectors (two joints)
using Vec4 = Vec<4>;  ///< the pendulum's state (q1, q2, dq1, dq2)

/// Every component of a fixed-size double vector finite: Eigen's allFinite(), but inlined (GCC
/// -O3 keeps Eigen's reduction an out-of-line call, once per check of every control cycle).
template <int N>
inline bool all_finite(const Vec<N>& v) {
  bool finite = true;
  for (int i = 0; i < N; ++i) finite = finite && std::isfinite(v[i]);
  return finite;
}

/// The most joints a plant may have: laws and the simulation are instantiated for 1 … kMaxJoints.
inline constexpr int kMaxJoints = 6;

}  // namespace sgfpt
