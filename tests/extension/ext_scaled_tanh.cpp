// A test sigmoid in one file, registered by one line: F(x) = c tanh(x + D). For 0 < c < 1,
// |F'| <= c < 1 everywhere, so F has exactly one fixed point and it is contractive.
#include <array>
#include <cmath>
#include <string_view>

#include <sgfpt/sigmoid/sigmoid.hpp>

namespace {

struct ScaledTanh {
  static constexpr std::string_view name = "test_scaled_tanh";
  struct Params {
    double c = 0.5;
    double D = 0.3;
    void fields(sgfpt::FieldVisitor& v) {
      v.number("c", c, sgfpt::Range{0.0, 1.0, true, true});
      v.number("D", D);
    }
    bool operator==(const Params&) const = default;
  };
  template <class T>
  static T F(const Params& p, T x, sgfpt::scalar::Mask<T>& in_domain) {
    using std::tanh;
    in_domain = true;
    return p.c * tanh(x + p.D);
  }
  template <class T>
  static T dF(const Params& p, T x) {
    using std::tanh;
    const T t = tanh(x + p.D);
    return p.c * (1.0 - t * t);
  }
  static std::array<double, 2> scan_range(const Params& p) { return {-p.c - 1.0, p.c + 1.0}; }
};

}  // namespace

SGFPT_REGISTER_SIGMOID(ScaledTanh);
