#include "sgfpt/sigmoid/sigmoid.hpp"

#include <cmath>
#include <limits>

namespace sgfpt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double g_of(Generator g, double x) {
  switch (g) {
    case Generator::tanh: return std::tanh(x);
    case Generator::logistic: return 1.0 / (1.0 + std::exp(-x));
    case Generator::algebraic: return x / (1.0 + std::fabs(x));
    case Generator::atan: return std::atan(x);
  }
  return kNaN;
}

double g_prime(Generator g, double x) {
  switch (g) {
    case Generator::tanh: { const double t = std::tanh(x); return 1.0 - t * t; }
    case Generator::logistic: { const double s = 1.0 / (1.0 + std::exp(-x)); return s * (1.0 - s); }
    case Generator::algebraic: { const double d = 1.0 + std::fabs(x); return 1.0 / (d * d); }
    case Generator::atan: return 1.0 / (1.0 + x * x);
  }
  return kNaN;
}

// g⁻¹(y); in_domain = false where y is outside g's open range.
double g_inverse(Generator g, double y, bool& in_domain) {
  switch (g) {
    case Generator::tanh:
      in_domain = y > -1.0 && y < 1.0;
      return in_domain ? std::atanh(y) : kNaN;
    case Generator::logistic:
      in_domain = y > 0.0 && y < 1.0;
      return in_domain ? std::log(y / (1.0 - y)) : kNaN;
    case Generator::algebraic:
      in_domain = y > -1.0 && y < 1.0;
      return in_domain ? y / (1.0 - std::fabs(y)) : kNaN;
    case Generator::atan: {
      constexpr double half_pi = 1.5707963267948966;
      in_domain = y > -half_pi && y < half_pi;
      return in_domain ? std::tan(y) : kNaN;
    }
  }
  in_domain = false;
  return kNaN;
}

}  // namespace

double Sigmoid::operator()(double x, bool& in_domain) const {
  switch (c_.kind) {
    case SigmoidKind::atanh_tanh:  // paper eq. 8: always defined, |tanh/2| <= 1/2
      in_domain = true;
      return std::atanh(std::tanh(x + c_.D) / 2.0);
    case SigmoidKind::tanh_generated:  // paper Fig. 1: g⁻¹(g(x) − K) + D, g = tanh
      return g_inverse(Generator::tanh, std::tanh(x) - c_.K, in_domain) + c_.D;
    case SigmoidKind::stretched:  // paper eq. 7
      in_domain = true;
      return c_.B * std::tanh(c_.a * (x + c_.b)) + c_.K;
    case SigmoidKind::generated:
      return g_inverse(c_.g, g_of(c_.g, x) - c_.K, in_domain) + c_.D;
  }
  in_domain = false;
  return kNaN;
}

double Sigmoid::derivative(double x) const {
  switch (c_.kind) {
    case SigmoidKind::atanh_tanh: {
      const double t = std::tanh(x + c_.D);
      const double u = t / 2.0;
      return (1.0 - t * t) / 2.0 / (1.0 - u * u);
    }
    case SigmoidKind::tanh_generated:
    case SigmoidKind::generated: {
      // d/dx g⁻¹(g(x) − K) = g'(x) / g'(g⁻¹(g(x) − K))
      const Generator g = c_.kind == SigmoidKind::generated ? c_.g : Generator::tanh;
      bool ok = true;
      const double inner = g_inverse(g, g_of(g, x) - c_.K, ok);
      return ok ? g_prime(g, x) / g_prime(g, inner) : kNaN;
    }
    case SigmoidKind::stretched: {
      const double t = std::tanh(c_.a * (x + c_.b));
      return c_.B * c_.a * (1.0 - t * t);
    }
  }
  return kNaN;
}

}  // namespace sgfpt
