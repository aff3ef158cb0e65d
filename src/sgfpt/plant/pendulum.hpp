/// @file
/// The 2-DoF pendulum of paper eq. 9 (docs/model.md §1): H(q) ddq + h(q, dq) = Q with
/// H = diag(m L², m L² sin² q1).
#pragma once

#include <cmath>
#include <string_view>
#include <type_traits>
#include <vector>

#include <sgfpt/params.hpp>
#include <sgfpt/plant/pendulum_params.hpp>
#include <sgfpt/plant/plant.hpp>

namespace sgfpt {

inline constexpr double kSingularSine = 1e-9;  ///< |sin q1| below this is singular

/// h(q, dq) of eq. 9a for parameters (m, L, g) and the given sine/cosine of q1.
template <class T, class S>
Vec<2, T> pendulum_h(S m, S L, S g, T s, T c, T dq1, T dq2) {
  const S mL2 = m * (L * L);
  return Vec<2, T>(-mL2 * s * c * (dq2 * dq2) + m * g * L * s, 2.0 * mL2 * s * c * dq1 * dq2);
}

/// ddq = H(q)⁻¹ (Q − h(q, dq)). Sets singular when |sin q1| < 1e-9 (then H is not invertible).
/// Inlined always: it is the innermost call of every integrator substep.
template <class T, class S = double>
[[gnu::always_inline]] inline Vec<2, T> pendulum_acceleration(const PendulumParamsOf<S>& p, std::type_identity_t<T> q1,
                                std::type_identity_t<T> dq1, std::type_identity_t<T> dq2,
                                const Vec<2, T>& Q, scalar::Mask<T>& singular) {
  using scalar::abs, scalar::sincos;
  const auto [s, c] = sincos(q1);
  singular = singular | (abs(s) < kSingularSine);
  const S mL2 = p.m * (p.L * p.L);
  const Vec<2, T> h = pendulum_h(p.m, p.L, p.g, s, c, dq1, dq2);
  return Vec<2, T>((Q[0] - h[0]) / mL2, (Q[1] - h[1]) / (mL2 * (s * s)));
}

/// The same for T = double, for callers that need no template argument.
inline Vec2 pendulum_acceleration(const PlantParams& p, double q1, double dq1, double dq2,
                                  const Vec2& Q, bool& singular) {
  return pendulum_acceleration<double>(p, q1, dq1, dq2, Q, singular);
}

class PendulumModel;  // sgfpt/model/approximate_model.hpp

/// The paper's plant (docs/model.md §1) as a Plant (sgfpt/plant/plant.hpp): `plant.kind` "pendulum", registered in builtins.cpp.
struct Pendulum {
  static constexpr int dofs = 2;  ///< two joints, q1 and q2
  static constexpr std::string_view name = "pendulum";  ///< its `plant.kind`
  static constexpr std::string_view singular_condition = "|sin q1| < 1e-9";  ///< the singular set, for messages
  using Params = PlantParams;  ///< m, L, g (paper Table I)
  /// The parameters over the scalar S (a batch: one run per lane).
  template <class S>
  using ParamsOf = PendulumParamsOf<S>;
  using Model = PendulumModel;  ///< exact, analytic, affine, soft, fully_soft

  static Params model_defaults() { return {1.0, 1.0, 10.0}; }  ///< paper Table I (approximate)

  /// ddq of eq. 9 through pendulum_acceleration(); sets singular on the singular set.
  template <class T, class S = double>
  [[gnu::always_inline]] static Vec<2, T> acceleration(const ParamsOf<S>& p, const Vec<2, T>& q, const Vec<2, T>& dq,
                                const Vec<2, T>& Q, scalar::Mask<T>& singular) {
    return pendulum_acceleration<T, S>(p, q[0], dq[0], dq[1], Q, singular);
  }
  /// Ĥ r + ĥ with the diagonal H multiplied out (the paper's arithmetic, bit for bit).
  template <class T, class S = double>
  static Vec<2, T> torque(const ParamsOf<S>& p, const Vec<2, T>& q, const Vec<2, T>& dq,
                          const Vec<2, T>& ddq) {
    using std::cos, std::sin;
    const T s = sin(q[0]), c = cos(q[0]);
    const S mL2 = p.m * (p.L * p.L);
    return Vec<2, T>(mL2 * ddq[0], mL2 * (s * s) * ddq[1]) +
           pendulum_h(p.m, p.L, p.g, s, c, dq[0], dq[1]);
  }
  /// H(q) = diag(m L², m L² sin² q1).
  template <class T, class S = double>
  static Mat<2, T> H(const ParamsOf<S>& p, const Vec<2, T>& q) {
    using std::sin;
    const T s = sin(q[0]);
    const S mL2 = p.m * (p.L * p.L);
    Mat<2, T> m = Mat<2, T>::Zero();
    m(0, 0) = mL2;
    m(1, 1) = mL2 * (s * s);
    return m;
  }
  /// h(q, dq) of eq. 9a.
  template <class T, class S = double>
  static Vec<2, T> h(const ParamsOf<S>& p, const Vec<2, T>& q, const Vec<2, T>& dq) {
    using std::cos, std::sin;
    return pendulum_h(p.m, p.L, p.g, T(sin(q[0])), T(cos(q[0])), dq[0], dq[1]);
  }
  /// The parameter vector θ = (m L², m g L).
  static std::vector<double> theta(const Params& p) {
    return {p.m * (p.L * p.L), p.m * p.g * p.L};
  }
  static constexpr int theta_size = 2;  ///< len θ
  /// Y with Y θ = H ddq_r + C dq_r + G, C from the Christoffel symbols of H (docs/model.md §15.1).
  template <class T>
  static Eigen::Matrix<T, 2, 2> regressor(const Vec<2, T>& q, const Vec<2, T>& dq,
                                          const Vec<2, T>& dq_r, const Vec<2, T>& ddq_r) {
    using std::cos, std::sin;
    const T s1 = sin(q[0]), c1 = cos(q[0]);
    Eigen::Matrix<T, 2, 2> Y;
    Y(0, 0) = ddq_r[0] - s1 * c1 * dq[1] * dq_r[1];
    Y(0, 1) = s1;
    Y(1, 0) = s1 * s1 * ddq_r[1] + s1 * c1 * (dq[1] * dq_r[0] + dq[0] * dq_r[1]);
    Y(1, 1) = T(0);
    return Y;
  }
};

static_assert(Plant<Pendulum> && HasRegressor<Pendulum>);

/// The pendulum's right-hand side, for the tests and benchmarks that drive it directly.
using PendulumRhs = PlantRhs<Pendulum>;

}  // namespace sgfpt
