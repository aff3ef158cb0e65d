/// @file
/// xsimd::batch<double, A> as a scalar type of the mathematics templated on T (sgfpt/scalar.hpp):
/// one run per vector lane, for the batch engine (issue 20; docs/model.md's equations, evaluated
/// lane by lane in the same order of operations). Comparisons give lane masks; min and max keep
/// std::min / std::max's choice on ties and NaN (xsimd's follow the instruction, which differ on
/// ±0 and NaN); sin, cos, tanh, atanh, exp are xsimd's, within a few ulps of glibc's, so a lane
/// agrees with the scalar engine to rounding, not bit for bit. Include it before the mathematics:
/// their calls scalar::select(…) etc. are qualified names, looked up where a template is defined.
#pragma once

#include <xsimd/xsimd.hpp>

#include <Eigen/Core>

#include <sgfpt/scalar.hpp>

namespace sgfpt {

/// The batch of doubles of architecture A (xsimd::sse2, xsimd::avx2, xsimd::avx512f, …).
template <class A>
using Batch = xsimd::batch<double, A>;

namespace scalar {

/// A batch's comparisons give a lane mask.
template <class A>
struct Traits<xsimd::batch<double, A>> {
  using Mask = xsimd::batch_bool<double, A>;  ///< one bit per lane
};

/// c ? a : b, lane by lane.
template <class A>
Batch<A> select(const xsimd::batch_bool<double, A>& c, const Batch<A>& a, const Batch<A>& b) {
  return xsimd::select(c, a, b);
}
/// std::min / std::max lane by lane: min(a, b) = b < a ? b : a, max(a, b) = a < b ? b : a.
/// More specialised than xsimd's own, which overload resolution therefore passes over.
/// @{
template <class A>
Batch<A> min(const Batch<A>& a, const Batch<A>& b) {
  return xsimd::select(b < a, b, a);
}
template <class A>
Batch<A> max(const Batch<A>& a, const Batch<A>& b) {
  return xsimd::select(a < b, b, a);
}
/// @}
/// (sin x, cos x) lane by lane, one range reduction for both.
template <class A>
std::pair<Batch<A>, Batch<A>> sincos(const Batch<A>& x) {
  return xsimd::sincos(x);
}
/// |x| and isfinite, lane by lane.
/// @{
template <class A>
Batch<A> abs(const Batch<A>& x) {
  return xsimd::abs(x);
}
template <class A>
xsimd::batch_bool<double, A> is_finite(const Batch<A>& x) {
  return xsimd::isfinite(x);
}
/// @}
/// Whether any / every / no lane of a mask is set.
/// @{
template <class A>
bool any(const xsimd::batch_bool<double, A>& m) {
  return xsimd::any(m);
}
template <class A>
bool all(const xsimd::batch_bool<double, A>& m) {
  return xsimd::all(m);
}
template <class A>
bool none(const xsimd::batch_bool<double, A>& m) {
  return !xsimd::any(m);
}
/// @}

}  // namespace scalar
}  // namespace sgfpt

namespace Eigen {
/// Fixed-size Eigen vectors of batches (Vec<n, Batch<A>>): a real, signed, non-integer scalar.
template <class A>
struct NumTraits<xsimd::batch<double, A>> : GenericNumTraits<double> {
  using Real = xsimd::batch<double, A>;        ///< itself: a real scalar
  using NonInteger = xsimd::batch<double, A>;  ///< itself
  using Nested = xsimd::batch<double, A>;      ///< held by value in expressions
  using Literal = double;                      ///< constants mix in as doubles
  /// Real, signed, trivially copyable; one operation per lane.
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 1, AddCost = 1, MulCost = 1 };
};
/// A batch and a double combine into a batch (v / T of the templated mathematics).
template <class A, class Op>
struct ScalarBinaryOpTraits<xsimd::batch<double, A>, double, Op> {
  using ReturnType = xsimd::batch<double, A>;  ///< the batch
};
/// A double and a batch combine into a batch (T_ * e of the templated mathematics).
template <class A, class Op>
struct ScalarBinaryOpTraits<double, xsimd::batch<double, A>, Op> {
  using ReturnType = xsimd::batch<double, A>;  ///< the batch
};
}  // namespace Eigen
