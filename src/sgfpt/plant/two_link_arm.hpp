/// @file
/// The planar two-link arm carrying a load, Slotine and Li's example 9.2 (docs/model.md §14):
/// H(q) ddq + C(q, dq) dq = Q in the horizontal plane (no gravity), linear in
/// θ = (a1, a2, a3, a4).
#pragma once

#include <cmath>
#include <string_view>
#include <type_traits>
#include <vector>

#include <sgfpt/params.hpp>
#include <sgfpt/plant/plant.hpp>

namespace sgfpt {

/// The arm's physical parameters (docs/model.md §14; Slotine and Li, example 9.2).
template <class S = double>
struct TwoLinkArmParamsOf {
  S m1 = S(1.0);  ///< mass of link 1 (kg)
  S l1 = S(1.0);  ///< length of link 1 (m)
  S me = S(2.0);  ///< mass of link 2 with its load (kg)
  S delta_e = S(0.5235987755982988);  ///< angle δe of the load's centre of mass (rad), 30°
  S I1 = S(0.12);  ///< inertia of link 1 about its centre of mass (kg m²)
  S lc1 = S(0.5);  ///< distance of link 1's centre of mass from joint 1 (m)
  S Ie = S(0.25);  ///< inertia of link 2 with its load about its centre of mass (kg m²)
  S lce = S(0.6);  ///< distance of the load's centre of mass from joint 2 (m)

  /// The descriptor's `plant` keys: masses and lengths > 0, inertias ≥ 0, δe any finite value.
  void fields(FieldVisitor& v) {
    v.number("m1", m1, positive);
    v.number("l1", l1, positive);
    v.number("me", me, positive);
    v.number("delta_e", delta_e);
    v.number("I1", I1, non_negative);
    v.number("lc1", lc1, positive);
    v.number("Ie", Ie, non_negative);
    v.number("lce", lce, positive);
  }
  /// Member-wise, for tests and round trips.
  bool operator==(const TwoLinkArmParamsOf&) const = default;
};
/// The arm's parameters of one run.
using TwoLinkArmParams = TwoLinkArmParamsOf<>;

/// The lumped parameters a1..a4 of (14.3), over the scalar S of the parameters.
template <class S = double>
struct TwoLinkArmLumpedOf {
  S a1;  ///< I1 + m1 lc1² + Ie + me lce² + me l1²
  S a2;  ///< Ie + me lce²
  S a3;  ///< me l1 lce cos δe
  S a4;  ///< me l1 lce sin δe
  /// (14.3) of the physical parameters p.
  static TwoLinkArmLumpedOf of(const TwoLinkArmParamsOf<S>& p) {
    using std::cos, std::sin;
    return {p.I1 + p.m1 * (p.lc1 * p.lc1) + p.Ie + p.me * (p.lce * p.lce) + p.me * (p.l1 * p.l1),
            p.Ie + p.me * (p.lce * p.lce), p.me * p.l1 * p.lce * cos(p.delta_e),
            p.me * p.l1 * p.lce * sin(p.delta_e)};
  }
};
/// The lumped parameters of one run.
using TwoLinkArmLumped = TwoLinkArmLumpedOf<>;

/// The two-link arm (docs/model.md §14) as a Plant (sgfpt/plant/plant.hpp): `plant.kind`
/// "two_link_arm", registered in builtins.cpp. Never singular: det H = a2 (a1 − a2) −
/// (me l1 lce)² cos²(q2 − δe) ≥ (Ie + me lce²)(I1 + m1 lc1² + me l1²) − (me l1 lce)² > 0 for
/// every q and every admissible parameter (m1, lc1 > 0).
struct TwoLinkArm {
  static constexpr int dofs = 2;  ///< two joints, q1 (shoulder) and q2 (elbow)
  static constexpr std::string_view name = "two_link_arm";  ///< its `plant.kind`
  using Params = TwoLinkArmParams;  ///< m1, l1, me, delta_e, I1, lc1, Ie, lce
  /// The parameters over the scalar S (a batch: one run per lane).
  template <class S>
  using ParamsOf = TwoLinkArmParamsOf<S>;

  /// H(q) of (14.4).
  template <class T, class S = double>
  static Mat<2, T> H(const ParamsOf<S>& p, const Vec<2, T>& q) {
    using std::cos, std::sin;
    return H_of<T>(TwoLinkArmLumpedOf<S>::of(p), T(cos(q[1])), T(sin(q[1])));
  }
  /// h(q, dq) = C(q, dq) dq of (14.5).
  template <class T, class S = double>
  static Vec<2, T> h(const ParamsOf<S>& p, const Vec<2, T>& q, const Vec<2, T>& dq) {
    using std::cos, std::sin;
    return h_of<T>(TwoLinkArmLumpedOf<S>::of(p), T(cos(q[1])), T(sin(q[1])), dq);
  }
  /// ddq solving H ddq = b = Q − h by Cramer's rule (docs/model.md §14); never singular. The
  /// lumped parameters and cos q2, sin q2 are computed once for H and h.
  template <class T, class S = double>
  static Vec<2, T> acceleration(const ParamsOf<S>& p, const Vec<2, T>& q, const Vec<2, T>& dq,
                                const Vec<2, T>& Q, scalar::Mask<T>&) {
    using std::cos, std::sin;
    const TwoLinkArmLumpedOf<S> a = TwoLinkArmLumpedOf<S>::of(p);
    const T c2 = cos(q[1]), s2 = sin(q[1]);
    const Mat<2, T> m = H_of<T>(a, c2, s2);
    const Vec<2, T> b = Q - h_of<T>(a, c2, s2, dq);
    const T det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    return Vec<2, T>((b[0] * m(1, 1) - m(0, 1) * b[1]) / det, (m(0, 0) * b[1] - m(1, 0) * b[0]) / det);
  }
  /// H of (14.4) for the lumped parameters a and c2 = cos q2, s2 = sin q2.
  template <class T, class S = double>
  static Mat<2, T> H_of(const TwoLinkArmLumpedOf<S>& a, std::type_identity_t<T> c2, std::type_identity_t<T> s2) {
    Mat<2, T> m;
    m(0, 0) = a.a1 + 2.0 * a.a3 * c2 + 2.0 * a.a4 * s2;  // (14.4)
    m(0, 1) = a.a2 + a.a3 * c2 + a.a4 * s2;
    m(1, 0) = m(0, 1);
    m(1, 1) = T(a.a2);
    return m;
  }
  /// h = C dq of (14.5) for the lumped parameters a and c2, s2, with η = a3 s2 − a4 c2.
  template <class T, class S = double>
  static Vec<2, T> h_of(const TwoLinkArmLumpedOf<S>& a, std::type_identity_t<T> c2, std::type_identity_t<T> s2,
                        const Vec<2, T>& dq) {
    const T eta = a.a3 * s2 - a.a4 * c2;
    // (14.5): C = [−η dq2, −η (dq1 + dq2); η dq1, 0]
    return Vec<2, T>(-eta * dq[1] * dq[0] - eta * (dq[0] + dq[1]) * dq[1], eta * dq[0] * dq[0]);
  }
  /// H(q) ddq + h(q, dq), (1.5).
  template <class T, class S = double>
  static Vec<2, T> torque(const ParamsOf<S>& p, const Vec<2, T>& q, const Vec<2, T>& dq,
                          const Vec<2, T>& ddq) {
    return Vec<2, T>(H<T>(p, q) * ddq + h<T>(p, q, dq));
  }
  /// The parameter vector θ = (a1, a2, a3, a4) of (14.3).
  static std::vector<double> theta(const Params& p) {
    const TwoLinkArmLumped a = TwoLinkArmLumped::of(p);
    return {a.a1, a.a2, a.a3, a.a4};
  }
  static constexpr int theta_size = 4;  ///< len θ
  /// Y of (14.6): Y θ = H ddq_r + C dq_r (G = 0).
  template <class T>
  static Eigen::Matrix<T, 2, 4> regressor(const Vec<2, T>& q, const Vec<2, T>& dq,
                                          const Vec<2, T>& dq_r, const Vec<2, T>& ddq_r) {
    using std::cos, std::sin;
    const T c2 = cos(q[1]), s2 = sin(q[1]);
    const T u = 2.0 * ddq_r[0] + ddq_r[1];
    const T w = dq[1] * dq_r[0] + dq[0] * dq_r[1] + dq[1] * dq_r[1];
    Eigen::Matrix<T, 2, 4> Y;
    Y(0, 0) = ddq_r[0];  // (14.6), row 1
    Y(0, 1) = ddq_r[1];
    Y(0, 2) = u * c2 - w * s2;
    Y(0, 3) = u * s2 + w * c2;
    Y(1, 0) = T(0);  // (14.6), row 2
    Y(1, 1) = ddq_r[0] + ddq_r[1];
    Y(1, 2) = c2 * ddq_r[0] + s2 * dq[0] * dq_r[0];
    Y(1, 3) = s2 * ddq_r[0] - c2 * dq[0] * dq_r[0];
    return Y;
  }
};

static_assert(Plant<TwoLinkArm> && HasRegressor<TwoLinkArm>);

}  // namespace sgfpt
