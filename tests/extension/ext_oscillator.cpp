// A test plant in one file, registered by one line: the damped linear oscillator
// m ddq + c dq + k q = Q (n = 1), with the default exact | analytic models.
#include <string_view>
#include <vector>

#include <sgfpt/simulation_impl.hpp>

namespace {

struct Oscillator {
  static constexpr int dofs = 1;
  static constexpr std::string_view name = "test_oscillator";
  struct Params {
    double m = 2.0;
    double c = 0.5;
    double k = 3.0;
    void fields(sgfpt::FieldVisitor& v) {
      v.number("m", m, sgfpt::positive);
      v.number("c", c);
      v.number("k", k);
    }
    bool operator==(const Params&) const = default;
  };
  template <class T>
  static sgfpt::Vec<1, T> acceleration(const Params& p, const sgfpt::Vec<1, T>& q,
                                       const sgfpt::Vec<1, T>& dq, const sgfpt::Vec<1, T>& Q,
                                       sgfpt::scalar::Mask<T>&) {
    return sgfpt::Vec<1, T>((Q[0] - p.c * dq[0] - p.k * q[0]) / p.m);
  }
  template <class T>
  static sgfpt::Vec<1, T> torque(const Params& p, const sgfpt::Vec<1, T>& q,
                                 const sgfpt::Vec<1, T>& dq, const sgfpt::Vec<1, T>& ddq) {
    return sgfpt::Vec<1, T>(p.m * ddq[0] + p.c * dq[0] + p.k * q[0]);
  }
  template <class T>
  static sgfpt::Mat<1, T> H(const Params& p, const sgfpt::Vec<1, T>&) {
    return sgfpt::Mat<1, T>::Constant(p.m);
  }
  template <class T>
  static sgfpt::Vec<1, T> h(const Params& p, const sgfpt::Vec<1, T>& q, const sgfpt::Vec<1, T>& dq) {
    return sgfpt::Vec<1, T>(p.c * dq[0] + p.k * q[0]);
  }
  static std::vector<double> theta(const Params& p) { return {p.m, p.c, p.k}; }
};

}  // namespace

SGFPT_REGISTER_PLANT(Oscillator);
