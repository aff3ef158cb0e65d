/// @file
/// Semi-implicit (symplectic) Euler for a mechanical system x = (q, dq) (docs/model.md §8):
/// dq ← dq + dt ddq(q, dq); q ← q + dt dq(new).
#pragma once

namespace sgfpt {

/// The fixed-step method `semi_implicit_euler`: velocities first, then positions from the new velocities.
struct SemiImplicitEuler {
  static constexpr const char* name = "semi_implicit_euler";  ///< its `integrator.kind`
  static constexpr int order = 1;  ///< its order of convergence
  static constexpr int stages = 1;  ///< right-hand sides per step
  static constexpr double stage_offsets[] = {0.0};  ///< each stage's time after the step's start, in steps

  /// The state's first half are positions, its second half their velocities; f(x) returns
  /// (dq, ddq), of which only the accelerations are used. A fixed-size state keeps its
  /// compile-time halves (the simulation's fast path); a dynamic one (FixedStepIntegrator)
  /// splits at run time.
  template <class System, class State>
  static void step(System& f, State& x, double dt) {
    if constexpr (State::RowsAtCompileTime > 0) {
      constexpr int n = State::RowsAtCompileTime / 2;
      const State dx = f(x);
      x.template tail<n>() += dt * dx.template tail<n>();
      x.template head<n>() += dt * x.template tail<n>();
    } else {
      const auto n = x.size() / 2;
      const State dx = f(x);
      x.tail(n) += dt * dx.tail(n);
      x.head(n) += dt * x.tail(n);
    }
  }
};

}  // namespace sgfpt
