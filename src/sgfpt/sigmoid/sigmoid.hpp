// Sigmoid generators F of the fixed point transformation (docs/mathematics.md §4.2), templated
// on the scalar T.
#pragma once

#include <cmath>
#include <limits>

#include <sgfpt/config.hpp>
#include <sgfpt/scalar.hpp>

namespace sgfpt {

namespace sigmoid_detail {

template <class T>
T g_of(Generator g, T x) {
  using std::atan, std::exp, std::tanh, scalar::abs;
  switch (g) {
    case Generator::tanh: return tanh(x);
    case Generator::logistic: return 1.0 / (1.0 + exp(-x));
    case Generator::algebraic: return x / (1.0 + abs(x));
    case Generator::atan: return atan(x);
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

template <class T>
T g_prime(Generator g, T x) {
  using std::exp, std::tanh, scalar::abs;
  switch (g) {
    case Generator::tanh: { const T t = tanh(x); return 1.0 - t * t; }
    case Generator::logistic: { const T s = 1.0 / (1.0 + exp(-x)); return s * (1.0 - s); }
    case Generator::algebraic: { const T d = 1.0 + abs(x); return 1.0 / (d * d); }
    case Generator::atan: return 1.0 / (1.0 + x * x);
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// g⁻¹(y); in_domain = false (and NaN) where y is outside g's open range.
template <class T>
T g_inverse(Generator g, T y, scalar::Mask<T>& in_domain) {
  using std::atanh, std::log, std::tan, scalar::abs, scalar::select;
  const T nan(std::numeric_limits<double>::quiet_NaN());
  switch (g) {
    case Generator::tanh:
      in_domain = y > -1.0 && y < 1.0;
      return scalar::any(in_domain) ? select(in_domain, atanh(y), nan) : nan;
    case Generator::logistic:
      in_domain = y > 0.0 && y < 1.0;
      return scalar::any(in_domain) ? select(in_domain, log(y / (1.0 - y)), nan) : nan;
    case Generator::algebraic:
      in_domain = y > -1.0 && y < 1.0;
      return scalar::any(in_domain) ? select(in_domain, y / (1.0 - abs(y)), nan) : nan;
    case Generator::atan: {
      constexpr double half_pi = 1.5707963267948966;
      in_domain = y > -half_pi && y < half_pi;
      return scalar::any(in_domain) ? select(in_domain, tan(y), nan) : nan;
    }
  }
  in_domain = false;
  return nan;
}

}  // namespace sigmoid_detail

// F(x) for one configured generator. Pure value type, cheap to copy.
class Sigmoid {
 public:
  explicit Sigmoid(const SigmoidConfig& config) : c_(config) {}

  // F(x). Sets in_domain = false (and returns NaN) where F is undefined, i.e. where
  // g(x) − K leaves the range of g (tanh_generated, generated).
  template <class T>
  T operator()(T x, scalar::Mask<T>& in_domain) const {
    using std::atanh, std::tanh;
    using namespace sigmoid_detail;
    switch (c_.kind) {
      case SigmoidKind::atanh_tanh:  // paper eq. 8: always defined, |tanh/2| <= 1/2
        in_domain = true;
        return atanh(tanh(x + c_.D) / 2.0);
      case SigmoidKind::tanh_generated:  // paper Fig. 1: g⁻¹(g(x) − K) + D, g = tanh
        return g_inverse(Generator::tanh, T(tanh(x) - c_.K), in_domain) + c_.D;
      case SigmoidKind::stretched:  // paper eq. 7
        in_domain = true;
        return c_.B * tanh(c_.a * (x + c_.b)) + c_.K;
      case SigmoidKind::generated:
        return g_inverse(c_.g, T(g_of(c_.g, x) - c_.K), in_domain) + c_.D;
    }
    in_domain = false;
    return T(std::numeric_limits<double>::quiet_NaN());
  }

  // dF/dx at x (only meaningful where F is defined).
  template <class T>
  T derivative(T x) const {
    using std::tanh;
    using namespace sigmoid_detail;
    switch (c_.kind) {
      case SigmoidKind::atanh_tanh: {
        const T t = tanh(x + c_.D);
        const T u = t / 2.0;
        return (1.0 - t * t) / 2.0 / (1.0 - u * u);
      }
      case SigmoidKind::tanh_generated:
      case SigmoidKind::generated: {
        // d/dx g⁻¹(g(x) − K) = g'(x) / g'(g⁻¹(g(x) − K))
        const Generator g = c_.kind == SigmoidKind::generated ? c_.g : Generator::tanh;
        scalar::Mask<T> ok = true;
        const T inner = g_inverse(g, T(g_of(g, x) - c_.K), ok);
        return scalar::select(ok, T(g_prime(g, x) / g_prime(g, inner)),
                              T(std::numeric_limits<double>::quiet_NaN()));
      }
      case SigmoidKind::stretched: {
        const T t = tanh(c_.a * (x + c_.b));
        return c_.B * c_.a * (1.0 - t * t);
      }
    }
    return T(std::numeric_limits<double>::quiet_NaN());
  }

  const SigmoidConfig& config() const { return c_; }

 private:
  SigmoidConfig c_;
};

}  // namespace sgfpt
