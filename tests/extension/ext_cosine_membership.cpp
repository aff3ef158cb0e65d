// A test membership in one file, registered by one line: the raised cosine
// μ(x) = (1 + cos(π (x − c) / w)) / 2 for |x − c| < w, else 0, of width w (by default the
// node spacing h, with which the bumps of a uniform partition sum to 1).
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include <sgfpt/fuzzy/membership.hpp>

namespace {

struct CosineMembership {
  static constexpr std::string_view name = "test_cosine";
  struct Params {
    double width = 0.0;  // 0: not given, resolved to the node spacing
    void fields(sgfpt::FieldVisitor& v) { v.number("width", width, sgfpt::positive); }
    bool operator==(const Params&) const = default;
  };
  template <class T>
  static T mu(const Params& p, T x, double center, double) {
    using std::cos, sgfpt::scalar::abs, sgfpt::scalar::select;
    const T u = (x - center) / p.width;
    return select(abs(u) < 1.0, T((1.0 + cos(std::numbers::pi * u)) / 2.0), T(0.0));
  }
  static std::string resolve(Params& p, double spacing) {
    if (p.width == 0.0) p.width = spacing;
    return "";
  }
};

}  // namespace

SGFPT_REGISTER_MEMBERSHIP(CosineMembership);
