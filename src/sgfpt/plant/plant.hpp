/// @file
/// What a plant is (docs/extending.md): H(q) ddq + h(q, dq) = Q for n joints, n a compile-time
/// constant. A plant is a struct P with
///
/// @code
///   static constexpr int dofs;                    // n
///   static constexpr std::string_view name;       // its `plant.kind`
///   struct Params { …; void fields(FieldVisitor&); bool operator==(const Params&) const; };
///   template <class T> static Vec<n, T> acceleration(const Params&, q, dq, Q, Mask<T>& singular);
///   template <class T> static Vec<n, T> torque(const Params&, q, dq, ddq);  // H(q) ddq + h(q, dq)
///   template <class T> static Mat<n, T> H(const Params&, q);
///   template <class T> static Vec<n, T> h(const Params&, q, dq);
///   static std::vector<double> theta(const Params&);  // the parameter vector θ
/// @endcode
///
/// and optionally `singular_condition` (the text of its singular set, for messages; a plant
/// without one is never singular), `model_defaults()` (the parameters of an `analytic` model
/// that gives none; by default Params{}) and `Model` (its own family of approximate models; by
/// default `AnalyticModel<P>`: `exact` and `analytic`) and a regressor for the law `slotine_li`
/// (docs/model.md §15.1): `static constexpr int theta_size` (p = len θ) and
/// `template <class T> static Eigen::Matrix<T, n, p> regressor(q, dq, dq_r, ddq_r)` with
/// Y θ = H(q) ddq_r + C(q, dq) dq_r + G(q). It becomes available by one line,
/// SGFPT_REGISTER_PLANT(P) (sgfpt/registry.hpp), or a line in builtins.cpp.
#pragma once

#include <concepts>
#include <span>
#include <string_view>
#include <vector>

#include <sgfpt/integrators/ode_system.hpp>
#include <sgfpt/loop/disturbance.hpp>
#include <sgfpt/params.hpp>
#include <sgfpt/scalar.hpp>
#include <sgfpt/types.hpp>

namespace sgfpt {

/// What SGFPT_REGISTER_PLANT requires of a plant P (see the file's description), 1 ≤ dofs ≤ kMaxJoints.
template <class P>
concept Plant = requires(const typename P::Params& p, const Vec<P::dofs>& v, bool& s) {
  { P::dofs } -> std::convertible_to<int>;
  { P::name } -> std::convertible_to<std::string_view>;
  { P::acceleration(p, v, v, v, s) } -> std::convertible_to<Vec<P::dofs>>;
  { P::torque(p, v, v, v) } -> std::convertible_to<Vec<P::dofs>>;
  { P::theta(p) } -> std::convertible_to<std::vector<double>>;
} && (P::dofs >= 1 && P::dofs <= kMaxJoints);

/// The most entries θ may have (a plant's theta_size), so that regressors need no heap.
inline constexpr int kMaxTheta = 12;

/// Plant P declares a regressor Y(q, dq, dq_r, ddq_r) of theta_size columns (see the file's description).
template <class P>
concept HasRegressor = requires(const Vec<P::dofs>& v) {
  { P::theta_size } -> std::convertible_to<int>;
  { P::template regressor<double>(v, v, v, v) }
      -> std::convertible_to<Eigen::Matrix<double, P::dofs, P::theta_size>>;
} && (P::theta_size >= 1 && P::theta_size <= kMaxTheta);

/// P::singular_condition, or "" for a plant that is never singular.
template <class P>
constexpr std::string_view singular_condition() {
  if constexpr (requires { P::singular_condition; }) return P::singular_condition;
  else return {};
}

/// The parameters of P's `analytic` model when the descriptor gives none: P::model_defaults(), else Params{}.
template <class P>
typename P::Params model_defaults() {
  if constexpr (requires { P::model_defaults(); }) return P::model_defaults();
  else return typename P::Params{};
}

/// The plant under a held input Q as a first-order system x' = f(x), x = (q, dq), for every
/// integrator: the fixed-step ones (templates) call operator() directly, inlined, never through
/// the vtable; SUNDIALS calls rhs() through the OdeSystem interface, which evaluates the same
/// operator(). Records (sticky) whether any evaluation met the singular set.
template <class P>
struct PlantRhs final : OdeSystem {
  static constexpr int n = P::dofs;  ///< joints
  using State = Vec<2 * n>;  ///< x = (q, dq)

  PlantRhs() = default;
  explicit PlantRhs(const typename P::Params& p) : params(p) {}  ///< the plant with parameters p

  typename P::Params params;  ///< the plant's parameters
  Vec<n> Q = Vec<n>::Zero();  ///< the held input
  bool singular = false;  ///< sticky: some evaluation met the singular set
  long evaluations = 0;  ///< evaluations of the right-hand side
  /// The disturbance torque added to Q (docs/model.md §17.1); null: none.
  const Disturbance<n>* disturbance = nullptr;
  long kappa = 0;  ///< κ of the disturbance's steps: the cycle being integrated

  /// Whether the right-hand side depends on time (a disturbance): only then do the fixed-step
  /// methods tell it where each step starts.
  bool time_dependent() const { return disturbance != nullptr; }
  /// A fixed-step method starts a step at t of length h whose stages sit at t + offsets[s]·h.
  void begin_step(double t, double h, std::span<const double> offsets) {
    step_start_ = t;
    step_ = h;
    offsets_ = offsets;
    stage_ = 0;
  }

  /// Inlined always into the fixed-step integrators' loops, as the hand-written pendulum was.
  [[gnu::always_inline]] State operator()(const State& x) {
    ++evaluations;
    Vec<n> input = Q;
    if (disturbance != nullptr) {
      // The stage's time t_k + i·h + offset (17.1); every stage at the step's start for a
      // method that does not say where its stages are, or the solver's time (rhs()).
      double t = step_start_;
      if (!offsets_.empty()) t = step_start_ + offsets_[stage_ % offsets_.size()] * step_;
      ++stage_;
      input = Q + disturbance->at(t, kappa);
    }
    const Vec<n> a = P::acceleration(params, Vec<n>(x.template head<n>()),
                                     Vec<n>(x.template tail<n>()), input, singular);
    State dx;
    dx.template head<n>() = x.template tail<n>();
    dx.template tail<n>() = a;
    return dx;
  }

  int dimension() const override { return 2 * n; }
  bool rhs(double t, const double* y, double* ydot) override {
    step_start_ = t;  // the solver's time, for a disturbance
    offsets_ = {};
    Eigen::Map<State> out(ydot);
    out = (*this)(State(Eigen::Map<const State>(y)));
    return !singular;  // a singular plant stops the integrator; the run reports it
  }

 private:
  double step_start_ = 0.0, step_ = 0.0;
  std::span<const double> offsets_;
  std::size_t stage_ = 0;
};

}  // namespace sgfpt
