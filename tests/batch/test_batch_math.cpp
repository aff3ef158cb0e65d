// The mathematics templated on T, instantiated on xsimd batches (sgfpt/batch/simd.hpp) for
// every compiled SIMD target and run on each this CPU has: every lane agrees with the scalar
// evaluation (T = double, glibc's libm) to 1e-12 relative, and the masks (the pendulum's
// singular set, a sigmoid's domain) are the scalar ones exactly; min / max keep std::min /
// std::max's choice on ±0 and NaN. The first bricks of the batch engine (issue 20).
#include <algorithm>
#include <cmath>
#include <memory>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <xsimd/xsimd.hpp>

#include "batch_kernels.hpp"
#include <sgfpt/fuzzy/membership.hpp>
#include <sgfpt/plant/pendulum.hpp>
#include <sgfpt/sigmoid/sigmoid.hpp>

namespace {

using namespace sgfpt;
using batch_test::Target;

constexpr std::size_t kN = 4096;  // a multiple of every target's lane count

const Target* const kTargets[] = {&batch_test::kSse2, &batch_test::kAvx2, &batch_test::kAvx512};

// |a − b| <= 1e-12 max(|b|, scale), or both NaN, or equal (infinities). scale: the size of the
// terms b is the difference of, where they cancel (a rounding of theirs is not relative to b).
::testing::AssertionResult close(double a, double b, double scale = 0.0) {
  if ((std::isnan(a) && std::isnan(b)) || a == b || std::fabs(a - b) <= 1e-12 * std::max(std::fabs(b), scale))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs scalar " << b;
}

std::vector<double> uniform(double lo, double hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(kN);
  for (double& x : v) x = u(rng);
  return v;
}

// Whether this CPU runs t (xsimd's CPUID, compiled here with the baseline flags).
bool runs(const Target& t) {
  const auto a = xsimd::available_architectures();
  switch (t.isa) {
    case batch_test::Isa::sse2: return a.sse2;
    case batch_test::Isa::fma3_avx2: return a.fma3_avx2;
    case batch_test::Isa::avx512f: return a.avx512f;
  }
  return false;
}

int run_targets() {
  int ran = 0;
  for (const Target* t : kTargets) ran += runs(*t);
  return ran;
}

TEST(BatchMath, ThisMachineRunsAtLeastTheBaseline) {
  EXPECT_TRUE(runs(batch_test::kSse2));
  EXPECT_EQ(batch_test::kSse2.lanes, 2u);
  EXPECT_EQ(batch_test::kAvx2.lanes, 4u);
  EXPECT_EQ(batch_test::kAvx512.lanes, 8u);
  EXPECT_GE(run_targets(), 1);
}

TEST(BatchMath, PendulumAccelerationPerLane) {
  const PlantParams p{0.5, 1.5, 9.81};
  std::vector<double> q1 = uniform(-3.5, 3.5, 1), dq1 = uniform(-4, 4, 2), dq2 = uniform(-4, 4, 3),
                      Q1 = uniform(-50, 50, 4), Q2 = uniform(-50, 50, 5);
  q1[7] = 0.0;  // on the singular set: |sin q1| < 1e-9
  q1[9] = 3e-10;
  q1[10] = -1e-8;  // near it, not on it
  for (const Target* t : kTargets) {
    if (!runs(*t)) continue;
    std::vector<double> a1(kN), a2(kN);
    std::unique_ptr<bool[]> singular(new bool[kN]);
    t->pendulum(p, kN, q1.data(), dq1.data(), dq2.data(), Q1.data(), Q2.data(), a1.data(), a2.data(), singular.get());
    for (std::size_t i = 0; i < kN; ++i) {
      bool s = false;
      const Vec2 a = pendulum_acceleration(p, q1[i], dq1[i], dq2[i], Vec2(Q1[i], Q2[i]), s);
      // (1.4): ddq = H⁻¹(Q − h); Q and h may nearly cancel.
      const double sn = std::sin(q1[i]), mL2 = p.m * p.L * p.L;
      const Vec2 h = pendulum_h(p.m, p.L, p.g, sn, std::cos(q1[i]), dq1[i], dq2[i]);
      ASSERT_TRUE(close(a1[i], a[0], (std::fabs(Q1[i]) + std::fabs(h[0])) / mL2)) << t->name << " lane " << i;
      if (!s) {  // on the set: ±inf or huge
        ASSERT_TRUE(close(a2[i], a[1], (std::fabs(Q2[i]) + std::fabs(h[1])) / (mL2 * sn * sn))) << t->name << " lane " << i;
      }
      ASSERT_EQ(singular[i], s) << t->name << " q1 = " << q1[i];
    }
    EXPECT_TRUE(singular[7] && singular[9] && !singular[10]) << t->name;
  }
}

TEST(BatchMath, SigmoidsAndTheirDomainsPerLane) {
  std::vector<double> x = uniform(-3, 3, 6);
  x[0] = std::numeric_limits<double>::quiet_NaN();
  for (const Target* t : kTargets) {
    if (!runs(*t)) continue;
    std::vector<double> y(kN);
    std::unique_ptr<bool[]> ok(new bool[kN]);
    t->atanh_tanh(0.3, kN, x.data(), y.data(), ok.get());
    for (std::size_t i = 0; i < kN; ++i) {
      bool s = true;
      const double f = AtanhTanh::F<double>(AtanhTanhParams{0.3}, x[i], s);
      ASSERT_TRUE(close(y[i], f)) << t->name << " atanh_tanh at " << x[i];
      ASSERT_EQ(ok[i], s);
    }
    // tanh_generated K = 0.5: undefined where tanh x − K <= −1, i.e. for x below atanh(−0.5).
    TanhGeneratedParams g;
    g.K = 0.5;
    g.D = 0.6;
    t->tanh_generated(g.K, g.D, kN, x.data(), y.data(), ok.get());
    int outside = 0;
    for (std::size_t i = 0; i < kN; ++i) {
      bool s = true;
      const double f = TanhGenerated::F<double>(g, x[i], s);
      ASSERT_EQ(ok[i], s) << t->name << " tanh_generated's domain at " << x[i];
      if (s) {
        ASSERT_TRUE(close(y[i], f)) << t->name << " tanh_generated at " << x[i];
      }
      outside += !s;
    }
    EXPECT_GT(outside, 100) << t->name;  // the test reaches the domain's edge
  }
}

TEST(BatchMath, TriangleMembershipAndStdMinMaxPerLane) {
  const std::vector<double> x = uniform(-4, 4, 7);
  std::vector<double> a = uniform(-1, 1, 8), b = uniform(-1, 1, 9);
  a[0] = 0.0, b[0] = -0.0;  // std::min(+0, −0) = +0: the first on a tie
  a[1] = -0.0, b[1] = 0.0;
  a[2] = std::numeric_limits<double>::quiet_NaN();  // std::min(NaN, b) = NaN, std::min(a, NaN) = a
  b[3] = std::numeric_limits<double>::quiet_NaN();
  for (const Target* t : kTargets) {
    if (!runs(*t)) continue;
    std::vector<double> mu(kN), lo(kN), hi(kN);
    t->triangle(0.785, 0.3927, kN, x.data(), mu.data());
    for (std::size_t i = 0; i < kN; ++i)
      ASSERT_EQ(mu[i], TriangleMembership::mu<double>(TriangleParams{}, x[i], 0.785, 0.3927)) << t->name;
    t->min_max(kN, a.data(), b.data(), lo.data(), hi.data());
    for (std::size_t i = 0; i < kN; ++i) {
      const double l = std::min(a[i], b[i]), h = std::max(a[i], b[i]);
      ASSERT_EQ(std::memcmp(&lo[i], &l, 8), 0) << t->name << " min lane " << i;
      ASSERT_EQ(std::memcmp(&hi[i], &h, 8), 0) << t->name << " max lane " << i;
    }
  }
}

}  // namespace
