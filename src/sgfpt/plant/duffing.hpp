/// @file
/// The Duffing oscillator (docs/model.md §14): m ddq + c dq + k q + k3 q³ = Q, n = 1; with the
/// defaults (k < 0 < k3) the forced double-well oscillator.
#pragma once

#include <string_view>
#include <vector>

#include <sgfpt/params.hpp>
#include <sgfpt/plant/plant.hpp>

namespace sgfpt {

/// The Duffing oscillator's parameters (docs/model.md §14).
template <class S = double>
struct DuffingParamsOf {
  S m = S(1.0);  ///< mass (kg)
  S c = S(0.3);  ///< linear damping (N s/m)
  S k = S(-1.0);  ///< linear stiffness (N/m); negative: a double well
  S k3 = S(1.0);  ///< cubic stiffness (N/m³)

  /// The descriptor's `plant` keys: m > 0, c, k, k3 any finite value.
  void fields(FieldVisitor& v) {
    v.number("m", m, positive);
    v.number("c", c);
    v.number("k", k);
    v.number("k3", k3);
  }
  /// Member-wise, for tests and round trips.
  bool operator==(const DuffingParamsOf&) const = default;
};
/// The Duffing oscillator's parameters of one run.
using DuffingParams = DuffingParamsOf<>;

/// The Duffing oscillator as a Plant (sgfpt/plant/plant.hpp): `plant.kind` "duffing",
/// registered in builtins.cpp. Never singular.
struct Duffing {
  static constexpr int dofs = 1;  ///< one coordinate q1
  static constexpr std::string_view name = "duffing";  ///< its `plant.kind`
  using Params = DuffingParams;  ///< m, c, k, k3
  /// The parameters over the scalar S (a batch: one run per lane).
  template <class S>
  using ParamsOf = DuffingParamsOf<S>;

  /// H = m (docs/model.md §14).
  template <class T, class S = double>
  static Mat<1, T> H(const ParamsOf<S>& p, const Vec<1, T>&) {
    return Mat<1, T>::Constant(T(p.m));
  }
  /// h = c dq + k q + k3 q³ (docs/model.md §14).
  template <class T, class S = double>
  static Vec<1, T> h(const ParamsOf<S>& p, const Vec<1, T>& q, const Vec<1, T>& dq) {
    return Vec<1, T>(p.c * dq[0] + p.k * q[0] + p.k3 * q[0] * q[0] * q[0]);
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
  /// The parameter vector θ = (m, c, k, k3).
  static std::vector<double> theta(const Params& p) { return {p.m, p.c, p.k, p.k3}; }
  static constexpr int theta_size = 4;  ///< len θ
  /// Y = (ddq_r, dq_r, q, q³) (docs/model.md §14): Y θ = m ddq_r + c dq_r + k q + k3 q³.
  template <class T>
  static Eigen::Matrix<T, 1, 4> regressor(const Vec<1, T>& q, const Vec<1, T>&,
                                          const Vec<1, T>& dq_r, const Vec<1, T>& ddq_r) {
    Eigen::Matrix<T, 1, 4> Y;
    Y(0, 0) = ddq_r[0];
    Y(0, 1) = dq_r[0];
    Y(0, 2) = q[0];
    Y(0, 3) = q[0] * q[0] * q[0];
    return Y;
  }
};

static_assert(Plant<Duffing> && HasRegressor<Duffing>);

}  // namespace sgfpt
