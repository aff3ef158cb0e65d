// One SIMD target's instantiation of the mathematics templated on T (batch_kernels.hpp); built
// with that target's flags and SGFPT_BATCH_ARCH (the xsimd architecture), SGFPT_BATCH_ISA (its
// Isa) and SGFPT_BATCH_TARGET (the Target's name) by sgfpt_batch_target()
// (src/sgfpt/batch/CMakeLists.txt).
#include "batch_kernels.hpp"

#include <sgfpt/batch/simd.hpp>
#include <sgfpt/fuzzy/membership.hpp>
#include <sgfpt/plant/pendulum.hpp>
#include <sgfpt/sigmoid/sigmoid.hpp>

namespace sgfpt::batch_test {
namespace {

using A = SGFPT_BATCH_ARCH;
using B = Batch<A>;
using M = xsimd::batch_bool<double, A>;
constexpr std::size_t W = B::size;

void store_mask(const M& m, bool* out) {
  double t[W];
  xsimd::select(m, B(1.0), B(0.0)).store_unaligned(t);
  for (std::size_t i = 0; i < W; ++i) out[i] = t[i] != 0.0;
}

void pendulum(const PlantParams& p, std::size_t n, const double* q1, const double* dq1, const double* dq2,
              const double* Q1, const double* Q2, double* a1, double* a2, bool* singular) {
  for (std::size_t i = 0; i < n; i += W) {
    M s(false);
    const Vec<2, B> Q(B::load_unaligned(Q1 + i), B::load_unaligned(Q2 + i));
    const Vec<2, B> a = pendulum_acceleration<B>(p, B::load_unaligned(q1 + i), B::load_unaligned(dq1 + i),
                                                 B::load_unaligned(dq2 + i), Q, s);
    a[0].store_unaligned(a1 + i);
    a[1].store_unaligned(a2 + i);
    store_mask(s, singular + i);
  }
}

template <class S>
void sigmoid(const typename S::Params& p, std::size_t n, const double* x, double* y, bool* in_domain) {
  for (std::size_t i = 0; i < n; i += W) {
    M ok(true);
    S::template F<B>(p, B::load_unaligned(x + i), ok).store_unaligned(y + i);
    store_mask(ok, in_domain + i);
  }
}

void atanh_tanh(double D, std::size_t n, const double* x, double* y, bool* in_domain) {
  AtanhTanhParams p;
  p.D = D;
  sigmoid<AtanhTanh>(p, n, x, y, in_domain);
}

void tanh_generated(double K, double D, std::size_t n, const double* x, double* y, bool* in_domain) {
  TanhGeneratedParams p;
  p.K = K;
  p.D = D;
  sigmoid<TanhGenerated>(p, n, x, y, in_domain);
}

void triangle(double center, double h, std::size_t n, const double* x, double* mu) {
  for (std::size_t i = 0; i < n; i += W)
    TriangleMembership::mu<B>(TriangleParams{}, B::load_unaligned(x + i), center, h).store_unaligned(mu + i);
}

void min_max(std::size_t n, const double* x, const double* y, double* lo, double* hi) {
  for (std::size_t i = 0; i < n; i += W) {
    const B a = B::load_unaligned(x + i), b = B::load_unaligned(y + i);
    scalar::min(a, b).store_unaligned(lo + i);
    scalar::max(a, b).store_unaligned(hi + i);
  }
}

}  // namespace

extern const Target SGFPT_BATCH_TARGET;
const Target SGFPT_BATCH_TARGET{A::name(), Isa::SGFPT_BATCH_ISA, W, pendulum, atanh_tanh, tanh_generated, triangle, min_max};

}  // namespace sgfpt::batch_test
