/// @file
/// Sigmoid generators F of the fixed point transformation (docs/model.md §4.2), templated
/// on the scalar T. Each built-in kind is one struct (name, Params, F, F', scan range) as any
/// registered kind is (sigmoid_registry.hpp); Sigmoid evaluates the built-ins inline through a
/// switch (the controller's hot path) and a registered kind through its entry.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <sgfpt/config.hpp>
#include <sgfpt/scalar.hpp>
#include <sgfpt/sigmoid/sigmoid_params.hpp>
#include <sgfpt/sigmoid/sigmoid_registry.hpp>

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

// d/dx g⁻¹(g(x) − K) = g'(x) / g'(g⁻¹(g(x) − K)).
template <class T>
T generated_slope(Generator g, double K, T x) {
  scalar::Mask<T> ok = true;
  const T inner = g_inverse(g, T(g_of(g, x) - K), ok);
  return scalar::select(ok, T(g_prime(g, x) / g_prime(g, inner)),
                        T(std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace sigmoid_detail

/// F(x) = atanh(tanh(x + D) / 2): paper eq. 8, always defined (|tanh/2| <= 1/2).
struct AtanhTanh {
  static constexpr std::string_view name = "atanh_tanh";  ///< the descriptor's `sigmoid.kind`
  using Params = AtanhTanhParams;  ///< its keys and defaults
  /// F(x); `in_domain` false (and NaN) where F is undefined.
  template <class T>
  static T F(const Params& p, T x, scalar::Mask<T>& in_domain) {
    using std::atanh, std::tanh;
    in_domain = true;
    return atanh(tanh(x + p.D) / 2.0);
  }
  /// F′(x).
  template <class T>
  static T dF(const Params& p, T x) {
    using std::tanh;
    const T t = tanh(x + p.D);
    const T u = t / 2.0;
    return (1.0 - t * t) / 2.0 / (1.0 - u * u);
  }
  /// The interval that holds every fixed point of F.
  static std::array<double, 2> scan_range(const Params&) { return {-1.0, 1.0}; }  // |F| < 0.55
};

/// F(x) = atanh(tanh(x) − K) + D: paper Fig. 1; undefined where |tanh(x) − K| >= 1.
struct TanhGenerated {
  static constexpr std::string_view name = "tanh_generated";  ///< the descriptor's `sigmoid.kind`
  using Params = TanhGeneratedParams;  ///< its keys and defaults
  /// F(x); `in_domain` false (and NaN) where F is undefined.
  template <class T>
  static T F(const Params& p, T x, scalar::Mask<T>& in_domain) {
    using std::tanh;
    return sigmoid_detail::g_inverse(Generator::tanh, T(tanh(x) - p.K), in_domain) + p.D;
  }
  /// F′(x).
  template <class T>
  static T dF(const Params& p, T x) {
    return sigmoid_detail::generated_slope(Generator::tanh, p.K, x);
  }
  /// The interval that holds every fixed point of F.
  static std::array<double, 2> scan_range(const Params& p) {
    const double r = 60.0 + std::fabs(p.D) + std::fabs(p.K);
    return {-r, r};
  }
};

/// F(x) = B tanh(a (x + b)) + K: paper eq. 7, F ∈ [K − |B|, K + |B|].
struct Stretched {
  static constexpr std::string_view name = "stretched";  ///< the descriptor's `sigmoid.kind`
  using Params = StretchedParams;  ///< its keys and defaults
  /// F(x); `in_domain` false (and NaN) where F is undefined.
  template <class T>
  static T F(const Params& p, T x, scalar::Mask<T>& in_domain) {
    using std::tanh;
    in_domain = true;
    return p.B * tanh(p.a * (x + p.b)) + p.K;
  }
  /// F′(x).
  template <class T>
  static T dF(const Params& p, T x) {
    using std::tanh;
    const T t = tanh(p.a * (x + p.b));
    return p.B * p.a * (1.0 - t * t);
  }
  /// The interval that holds every fixed point of F.
  static std::array<double, 2> scan_range(const Params& p) {
    const double r = std::fabs(p.B) + 1.0;
    return {p.K - r, p.K + r};
  }
};

/// F(x) = g⁻¹(g(x) − K) + D for a generator g; undefined where g(x) − K leaves g's range.
struct Generated {
  static constexpr std::string_view name = "generated";  ///< the descriptor's `sigmoid.kind`
  using Params = GeneratedParams;  ///< its keys and defaults
  /// F(x); `in_domain` false (and NaN) where F is undefined.
  template <class T>
  static T F(const Params& p, T x, scalar::Mask<T>& in_domain) {
    using namespace sigmoid_detail;
    return g_inverse(p.g, T(g_of(p.g, x) - p.K), in_domain) + p.D;
  }
  /// F′(x).
  template <class T>
  static T dF(const Params& p, T x) {
    return sigmoid_detail::generated_slope(p.g, p.K, x);
  }
  /// The interval that holds every fixed point of F.
  static std::array<double, 2> scan_range(const Params& p) {
    const double r = 60.0 + std::fabs(p.D) + std::fabs(p.K);
    return {-r, r};
  }
};

/// F(x) for one configured sigmoid: cheap to copy (a registered kind's parameters are shared).
class Sigmoid {
 public:
  /// Throws std::invalid_argument for an unregistered kind, std::logic_error when the
  /// parameters are not the kind's Params.
  explicit Sigmoid(const SigmoidConfig& config);
  /// @{
  /// Out of line (sigmoid.cpp), as the constructor: the batch engine's SIMD files copy a
  /// Sigmoid but must not emit its code (docs/batch.md, "One binary for every x86-64").
  Sigmoid(const Sigmoid&);
  Sigmoid(Sigmoid&&) noexcept;
  Sigmoid& operator=(const Sigmoid&);
  Sigmoid& operator=(Sigmoid&&) noexcept;
  ~Sigmoid();
  /// @}

  /// F(x). Sets in_domain = false (and returns NaN) where F is undefined.
  template <class T>
  T operator()(T x, scalar::Mask<T>& in_domain) const {
    switch (tag_) {
      case Tag::atanh_tanh: return AtanhTanh::F(atanh_tanh_, x, in_domain);
      case Tag::tanh_generated: return TanhGenerated::F(tanh_generated_, x, in_domain);
      case Tag::stretched: return Stretched::F(stretched_, x, in_domain);
      case Tag::generated: return Generated::F(generated_, x, in_domain);
      case Tag::registered:
        // Through its entry, on doubles only (a SIMD batch would need the entry to carry
        // F<batch> as well).
        if constexpr (std::is_same_v<T, double>) return entry_->value(params_, x, in_domain);
        else throw std::logic_error(kDoublesOnly);
    }
    in_domain = false;
    return T(std::numeric_limits<double>::quiet_NaN());
  }

  /// dF/dx at x (only meaningful where F is defined).
  template <class T>
  T derivative(T x) const {
    switch (tag_) {
      case Tag::atanh_tanh: return AtanhTanh::dF(atanh_tanh_, x);
      case Tag::tanh_generated: return TanhGenerated::dF(tanh_generated_, x);
      case Tag::stretched: return Stretched::dF(stretched_, x);
      case Tag::generated: return Generated::dF(generated_, x);
      case Tag::registered:
        if constexpr (std::is_same_v<T, double>) return entry_->slope(params_, x);
        else throw std::logic_error(kDoublesOnly);
    }
    return T(std::numeric_limits<double>::quiet_NaN());
  }

  /// The interval that contains every fixed point of F.
  std::array<double, 2> scan_range() const {
    switch (tag_) {
      case Tag::atanh_tanh: return AtanhTanh::scan_range(atanh_tanh_);
      case Tag::tanh_generated: return TanhGenerated::scan_range(tanh_generated_);
      case Tag::stretched: return Stretched::scan_range(stretched_);
      case Tag::generated: return Generated::scan_range(generated_);
      case Tag::registered: return entry_->scan_range(params_);
    }
    return kDefaultSigmoidScanRange;
  }

 private:
  enum class Tag { atanh_tanh, tanh_generated, stretched, generated, registered };
  static constexpr const char* kDoublesOnly = "registered sigmoid kinds are evaluated on doubles";

  static std::string mismatch(const std::string& kind) {
    return "the parameters of sigmoid kind '" + kind + "' are not its Params";
  }

  template <class S>
  bool bind(const SigmoidConfig& c, typename S::Params& out, Tag tag) {
    if (c.kind != S::name) return false;
    const typename S::Params* p = c.params.get<typename S::Params>();
    if (p == nullptr) throw std::logic_error(mismatch(c.kind));
    out = *p;
    tag_ = tag;
    return true;
  }

  Tag tag_ = Tag::atanh_tanh;
  AtanhTanhParams atanh_tanh_;
  TanhGeneratedParams tanh_generated_;
  StretchedParams stretched_;
  GeneratedParams generated_;
  const SigmoidEntry* entry_ = nullptr;           // a registered kind: its entry,
  std::shared_ptr<const SigmoidConfig> config_;  // its parameters (shared by copies)
  const void* params_ = nullptr;                 // as its Params, in *config_
};

}  // namespace sgfpt
