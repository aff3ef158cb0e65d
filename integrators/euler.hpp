/// @file
/// Explicit Euler, paper-exact (docs/model.md §8): x ← x + dt f(x), q and dq both from the old state.
#pragma once

namespace sgfpt {

/// The fixed-step method `euler`: explicit Euler.
struct Euler {
  static constexpr const char* name = "euler";  ///< its `integrator.kind`
  static constexpr int order = 1;  ///< its order of convergence
  static constexpr int stages = 1;  ///< right-hand sides per step
  static constexpr double stage_offsets[] = {0.0};  ///< each stage's time after the step's start, in steps

  /// f: any callable State -> State (the system x' = f(x)); inlined, no virtual call.
  template <class System, class State>
  static void step(System& f, State& x, double dt) {
    x = x + dt * f(x);
  }
};

}  // namespace sgfpt
