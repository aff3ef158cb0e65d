/// @file
/// Branch-free helpers for the mathematics templated on the scalar type T (docs/extending.md): the
/// value tests of the control law (the tuner's sign test, clamps, the SGFPT threshold, domain
/// checks) go through these so that the same source serves T = double and, later, a SIMD batch
/// (whose overloads live beside the batch type and are found by argument-dependent lookup).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace sgfpt::scalar {

/// The result type of a comparison of two T: bool for double, a lane mask for a batch.
template <class T>
struct Traits {
  using Mask = bool;  ///< bool: a double's comparisons
};
/// Traits<T>::Mask: what a comparison of two T gives.
template <class T>
using Mask = typename Traits<T>::Mask;

/// c ? a : b, per lane. Both arguments are evaluated.
inline double select(bool c, double a, double b) { return c ? a : b; }
/// std::min / std::max exactly: min(a, b) = b < a ? b : a, max(a, b) = a < b ? b : a.
/// @{
inline double min(double a, double b) { return std::min(a, b); }
inline double max(double a, double b) { return std::max(a, b); }
/// @}
/// (sin x, cos x), per lane: one range reduction for both (GCC makes one sincos call of the two
/// for a double, as it did of the separate calls).
inline std::pair<double, double> sincos(double x) { return {std::sin(x), std::cos(x)}; }
/// |x| and std::isfinite, per lane.
/// @{
inline double abs(double x) { return std::fabs(x); }
inline bool is_finite(double x) { return std::isfinite(x); }
/// @}
/// Whether any / every lane of a mask is set.
/// @{
inline bool any(bool m) { return m; }
inline bool all(bool m) { return m; }
inline bool none(bool m) { return !m; }
/// @}

}  // namespace sgfpt::scalar
