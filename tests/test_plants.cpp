// The plants of docs/model.md §§1, 14 (pendulum, two_link_arm, duffing, van_der_pol): H and h
// against the textbook forms in the physical parameters, the regressor's structure (14.1) and,
// for the mechanical plants, C from the Christoffel symbols of H with Ḣ − 2C skew-symmetric, and
// acceleration and torque inverse to each other. The runs are in test_plants_runs.cpp.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <sgfpt/plant/duffing.hpp>
#include <sgfpt/plant/pendulum.hpp>
#include <sgfpt/plant/two_link_arm.hpp>
#include <sgfpt/plant/van_der_pol.hpp>

using namespace sgfpt;

namespace {

constexpr int kStates = 200;     // random states per check
constexpr double kRel = 1e-6;    // relative tolerance of the finite-difference checks
constexpr double kFd = 1e-5;     // central-difference step (error ~ kFd² ≈ 1e-10)

std::mt19937_64& rng() {
  static std::mt19937_64 g(20261217);
  return g;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }

template <int N>
Vec<N> random_vec(double lo, double hi) {
  Vec<N> v;
  for (int i = 0; i < N; ++i) v[i] = uniform(lo, hi);
  return v;
}

// q away from the pendulum's singular set sin q1 = 0 (the other plants take any q).
template <class P>
Vec<P::dofs> random_q() {
  Vec<P::dofs> q = random_vec<P::dofs>(-3.0, 3.0);
  if constexpr (std::is_same_v<P, Pendulum>) q[0] = uniform(0.3, 2.8);
  return q;
}

template <class A, class B>
void expect_close(const A& a, const B& b, const char* what) {
  const double scale = 1.0 + std::max(a.template lpNorm<Eigen::Infinity>(), b.template lpNorm<Eigen::Infinity>());
  EXPECT_LE((a - b).template lpNorm<Eigen::Infinity>(), kRel * scale) << what << "\n" << a << "\nvs\n" << b;
}

// ---- the physical (textbook) forms, independent of a1..a4 ----

// The arm's H from its kinetic energy T = ½ dqᵀ H dq: link 1 (mass m1 at lc1 along q1, inertia
// I1) and link 2 with its load (mass me at lce from joint 2 along q1 + q2 − δe, inertia Ie):
// H = m1 J1ᵀJ1 + I1 e1 e1ᵀ + me JeᵀJe + Ie (1,1)ᵀ(1,1), J the Jacobians of the centres of mass.
// This gives H11 = I1 + m1 lc1² + Ie + me (l1² + lce² + 2 l1 lce cos(q2 − δe)),
// H12 = Ie + me (lce² + l1 lce cos(q2 − δe)), H22 = Ie + me lce²: the sign of δe is that of
// (14.3)–(14.4), where 2 a3 c2 + 2 a4 s2 = 2 me l1 lce cos(q2 − δe).
Mat<2> arm_H_physical(const TwoLinkArmParams& p, const Vec2& q) {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double se = std::sin(q[0] + q[1] - p.delta_e), ce = std::cos(q[0] + q[1] - p.delta_e);
  Eigen::Matrix2d J1, Je;
  J1 << -p.lc1 * s1, 0, p.lc1 * c1, 0;
  Je << -p.l1 * s1 - p.lce * se, -p.lce * se, p.l1 * c1 + p.lce * ce, p.lce * ce;
  Mat<2> H = p.m1 * J1.transpose() * J1 + p.me * Je.transpose() * Je;
  H(0, 0) += p.I1;
  H += p.Ie * Mat<2>::Ones();
  return H;
}
// Lagrange's equations on that H: only ∂H/∂q2 ≠ 0, = −me l1 lce sin(q2 − δe) (2, 1; 1, 0).
Vec2 arm_h_physical(const TwoLinkArmParams& p, const Vec2& q, const Vec2& dq) {
  const double k = p.me * p.l1 * p.lce * std::sin(q[1] - p.delta_e);
  return Vec2(-k * (2 * dq[0] * dq[1] + dq[1] * dq[1]), k * dq[0] * dq[0]);
}
// The pendulum as a point mass m at L (sin q1 cos q2, sin q1 sin q2, −cos q1): H = m JᵀJ,
// G = ∂V/∂q with V = −m g L cos q1.
Mat<2> pendulum_H_physical(const PlantParams& p, const Vec2& q) {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  Eigen::Matrix<double, 3, 2> J;
  J << p.L * c1 * c2, -p.L * s1 * s2, p.L * c1 * s2, p.L * s1 * c2, p.L * s1, 0;
  return p.m * J.transpose() * J;
}

// ---- the regressor's structure ----

template <class P>
Vec<P::dofs> Y_theta(const typename P::Params& p, const Vec<P::dofs>& q, const Vec<P::dofs>& dq,
                     const Vec<P::dofs>& dq_r, const Vec<P::dofs>& ddq_r) {
  const std::vector<double> t = P::theta(p);
  EXPECT_EQ(static_cast<int>(t.size()), P::theta_size);
  const Eigen::Map<const Eigen::Matrix<double, P::theta_size, 1>> theta(t.data());
  return P::template regressor<double>(q, dq, dq_r, ddq_r) * theta;
}

// C implied by the regressor: column j = Y(q, dq, e_j, 0) θ − G (Y θ is linear in dq_r, ddq_r).
template <class P>
Mat<P::dofs> C_of_regressor(const typename P::Params& p, const Vec<P::dofs>& q, const Vec<P::dofs>& dq) {
  constexpr int n = P::dofs;
  const Vec<n> G = P::h(p, q, Vec<n>(Vec<n>::Zero()));
  Mat<n> C;
  for (int j = 0; j < n; ++j) C.col(j) = Y_theta<P>(p, q, dq, Vec<n>(Vec<n>::Unit(j)), Vec<n>(Vec<n>::Zero())) - G;
  return C;
}

// ∂H/∂q_k by central differences.
template <class P>
Mat<P::dofs> dH(const typename P::Params& p, const Vec<P::dofs>& q, int k) {
  Vec<P::dofs> a = q, b = q;
  a[k] += kFd;
  b[k] -= kFd;
  return (P::H(p, a) - P::H(p, b)) / (2 * kFd);
}

template <class P>
void check_structure(const typename P::Params& p, bool mechanical) {
  constexpr int n = P::dofs;
  for (int s = 0; s < kStates; ++s) {
    const Vec<n> q = random_q<P>(), dq = random_vec<n>(-2, 2), dq_r = random_vec<n>(-2, 2),
                 ddq_r = random_vec<n>(-5, 5);
    const Mat<n> H = P::H(p, q);
    const Vec<n> G = P::h(p, q, Vec<n>(Vec<n>::Zero()));
    const Mat<n> C = C_of_regressor<P>(p, q, dq);
    expect_close(Y_theta<P>(p, q, dq, dq_r, ddq_r), Vec<n>(H * ddq_r + C * dq_r + G), "Y θ = H ddq_r + C dq_r + G");
    expect_close(Vec<n>(C * dq), Vec<n>(P::h(p, q, dq) - G), "C dq = h − G");
    if (!mechanical) continue;
    Mat<n> Cchr = Mat<n>::Zero(), Hdot = Mat<n>::Zero();
    Mat<n> d[n];
    for (int k = 0; k < n; ++k) d[k] = dH<P>(p, q, k);
    for (int k = 0; k < n; ++k) Hdot += d[k] * dq[k];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) Cchr(i, j) += 0.5 * (d[k](i, j) + d[j](i, k) - d[i](j, k)) * dq[k];
    expect_close(C, Cchr, "C = Christoffel symbols of H");
    const Mat<n> N = Hdot - 2 * C;
    expect_close(Mat<n>(N + N.transpose()), Mat<n>(Mat<n>::Zero()), "Ḣ − 2C skew-symmetric");
  }
}

template <class P>
void check_inverse(const typename P::Params& p) {
  constexpr int n = P::dofs;
  for (int s = 0; s < kStates; ++s) {
    const Vec<n> q = random_q<P>(), dq = random_vec<n>(-2, 2), Q = random_vec<n>(-10, 10),
                 ddq = random_vec<n>(-10, 10);
    bool singular = false;
    const Vec<n> a = P::acceleration(p, q, dq, Q, singular);
    EXPECT_FALSE(singular);
    EXPECT_LE((P::torque(p, q, dq, a) - Q).template lpNorm<Eigen::Infinity>(), 1e-11 * (1 + Q.template lpNorm<Eigen::Infinity>()));
    const Vec<n> b = P::acceleration(p, q, dq, Vec<n>(P::torque(p, q, dq, ddq)), singular);
    EXPECT_LE((b - ddq).template lpNorm<Eigen::Infinity>(), 1e-10 * (1 + ddq.template lpNorm<Eigen::Infinity>()));
  }
}

}  // namespace

TEST(Plants, ArmHAndhAreTheTextbookFormsInThePhysicalParameters) {
  for (const TwoLinkArmParams& p : {TwoLinkArmParams{}, TwoLinkArmParams{1.5, 0.8, 0.7, -1.2, 0.0, 0.3, 0.05, 0.9}}) {
    for (int s = 0; s < kStates; ++s) {
      const Vec2 q = random_vec<2>(-3, 3), dq = random_vec<2>(-2, 2);
      expect_close(TwoLinkArm::H(p, q), arm_H_physical(p, q), "H");
      expect_close(TwoLinkArm::h(p, q, dq), arm_h_physical(p, q, dq), "h");
      const Mat<2> H = TwoLinkArm::H(p, q);
      EXPECT_GT(H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0), 0.0);  // positive definite: never singular
    }
  }
  // θ = (a1, a2, a3, a4) of (14.3) at the defaults.
  const std::vector<double> t = TwoLinkArm::theta(TwoLinkArmParams{});
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(t[0], 0.12 + 0.25 + 0.25 + 2 * 0.36 + 2, 1e-15);
  EXPECT_NEAR(t[1], 0.25 + 0.72, 1e-15);
  EXPECT_NEAR(t[2], 1.2 * std::cos(std::numbers::pi / 6), 1e-15);
  EXPECT_NEAR(t[3], 1.2 * std::sin(std::numbers::pi / 6), 1e-15);
}

TEST(Plants, PendulumHAndGravityAreThoseOfAPointMassOnASphere) {
  const PlantParams p{};
  for (int s = 0; s < kStates; ++s) {
    const Vec2 q = random_q<Pendulum>();
    expect_close(Pendulum::H(p, q), pendulum_H_physical(p, q), "H");
    expect_close(Pendulum::h(p, q, Vec2(Vec2::Zero())), Vec2(p.m * p.g * p.L * std::sin(q[0]), 0.0), "G");
  }
}

TEST(Plants, OneDofPlantsAreTheirEquations) {
  const DuffingParams d{1.3, 0.2, -0.7, 1.9};
  const VanDerPolParams v{0.8, 1.7, 2.1};
  for (int s = 0; s < kStates; ++s) {
    const Vec<1> q = random_vec<1>(-2, 2), dq = random_vec<1>(-2, 2);
    const double x = q[0], y = dq[0];
    EXPECT_EQ(Duffing::H(d, q)(0, 0), 1.3);
    EXPECT_NEAR(Duffing::h(d, q, dq)[0], 0.2 * y - 0.7 * x + 1.9 * x * x * x, 1e-13);
    EXPECT_EQ(VanDerPol::H(v, q)(0, 0), 0.8);
    EXPECT_NEAR(VanDerPol::h(v, q, dq)[0], -1.7 * (1 - x * x) * y + 2.1 * x, 1e-13);
  }
  EXPECT_EQ(Duffing::theta(d), (std::vector<double>{1.3, 0.2, -0.7, 1.9}));
  EXPECT_EQ(VanDerPol::theta(v), (std::vector<double>{0.8, 1.7, 2.1}));
}

TEST(Plants, RegressorOfThePendulumIsItsChristoffelStructure) { check_structure<Pendulum>(PlantParams{}, true); }
TEST(Plants, RegressorOfTheArmIsItsChristoffelStructure) {
  check_structure<TwoLinkArm>(TwoLinkArmParams{}, true);
  check_structure<TwoLinkArm>(TwoLinkArmParams{1.5, 0.8, 0.7, -1.2, 0.0, 0.3, 0.05, 0.9}, true);
}
TEST(Plants, RegressorOfDuffingMatchesHAndh) { check_structure<Duffing>(DuffingParams{}, false); }
TEST(Plants, RegressorOfVanDerPolMatchesHAndh) { check_structure<VanDerPol>(VanDerPolParams{}, false); }

TEST(Plants, AccelerationAndTorqueAreInverse) {
  check_inverse<Pendulum>(PlantParams{});
  check_inverse<TwoLinkArm>(TwoLinkArmParams{});
  check_inverse<Duffing>(DuffingParams{});
  check_inverse<VanDerPol>(VanDerPolParams{});
}
