/// @file
/// The Van der Pol oscillator (docs/model.md §14): m ddq − μ (1 − q²) dq + k q = Q, n = 1.
#pragma once

#include <string_view>
#include <vector>

#include <sgfpt/params.hpp>
#include <sgfpt/plant/plant.hpp>

namespace sgfpt {

/// The Van der Pol oscillator's parameters (docs/model.md §14).
template <class S = double>
struct VanDerPolParamsOf {
  S m = S(1.0);  ///< mass (kg)
  S mu = S(1.0);  ///< μ: the strength of the nonlinear damping
  S k = S(1.0);  ///< linear stiffness (N/m)

  /// The descriptor's `plant` keys: m > 0, mu and k any finite value.
  void fields(FieldVisitor& v) {
    v.number("m", m, positive);
    v.number("mu", mu);
    v.number("k", k);
  }
  /// Member-wise, for tests and round trips.
  bool operator==(const VanDerPolParamsOf&) const = default;
};
/// The Van der Pol oscillator's parameters of one run.
using VanDerPolParams = VanDerPolParamsOf<>;

/// The Van der Pol oscillator as a Plant (sgfpt/plant/plant.hpp): `plant.kind` "van_der_pol",
/// registered in builtins.cpp. Never singular.
struct VanDerPol {
  static constexpr int dofs = 1;  ///< one coordinate q1
  static constexpr std::string_view name = "van_der_pol";  ///< its `plant.kind`
  using Params = VanDerPolParams;  ///< m, mu, k
  /// The parameters over the scalar S (a batch: one run per lane).
  template <class S>
  using ParamsOf = VanDerPolParamsOf<S>;

  /// H = m (docs/model.md §14).
  template <class T, class S = double>
  static Mat<1, T> H(const ParamsOf<S>& p, const Vec<1, T>&) {
    return Mat<1, T>::Constant(T(p.m));
  }
  /// h = −μ (1 − q²) dq + k q (docs/model.md §14).
  template <class T, class S = double>
  static Vec<1, T> h(const ParamsOf<S>& p, const Vec<1, T>& q, const Vec<1, T>& dq) {
    return Vec<1, T>(-p.mu * (1.0 - q[0] * q[0]) * dq[0] + p.k * q[0]);
  }
  /// ddq = (Q − h) / m.
  template <class T, class S = double>
  static Vec<1, T> acceleration(const ParamsOf<S>& p, const Vec<1, T>& q, const Vec<1, T>& dq,
                                const Vec<1, T>& Q, scalar::Mask<T>&) {
    return Vec<1, T>((Q[0] - h<T>(p, q, dq)[0]) / p.m);
  }
  /// m ddq + h(q, dq), (1.5).
  template <class T, class S = double>
  static Vec<1, T> torque(const ParamsOf<S>& p, const Vec<1, T>& q, const Vec<1, T>& dq,
                          const Vec<1, T>& ddq) {
    return Vec<1, T>(p.m * ddq[0] + h<T>(p, q, dq)[0]);
  }
  /// The parameter vector θ = (m, μ, k).
  static std::vector<double> theta(const Params& p) { return {p.m, p.mu, p.k}; }
  static constexpr int theta_size = 3;  ///< len θ
  /// Y = (ddq_r, −(1 − q²) dq_r, q) (docs/model.md §14): Y θ = m ddq_r − μ (1 − q²) dq_r + k q.
  template <class T>
  static Eigen::Matrix<T, 1, 3> regressor(const Vec<1, T>& q, const Vec<1, T>&,
                                          const Vec<1, T>& dq_r, const Vec<1, T>& ddq_r) {
    Eigen::Matrix<T, 1, 3> Y;
    Y(0, 0) = ddq_r[0];
    Y(0, 1) = -(1.0 - q[0] * q[0]) * dq_r[0];
    Y(0, 2) = q[0];
    return Y;
  }
};

static_assert(Plant<VanDerPol> && HasRegressor<VanDerPol>);

}  // namespace sgfpt
