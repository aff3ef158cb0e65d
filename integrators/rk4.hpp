/// @file
/// Classical fourth-order Runge–Kutta (docs/model.md §8).
#pragma once

namespace sgfpt {

/// The fixed-step method `rk4`: the classical fourth-order Runge–Kutta method.
struct Rk4 {
  static constexpr const char* name = "rk4";  ///< its `integrator.kind`
  static constexpr int order = 4;  ///< its order of convergence
  static constexpr int stages = 4;  ///< right-hand sides per step
  static constexpr double stage_offsets[] = {0.0, 0.5, 0.5, 1.0};  ///< each stage's time after the step's start, in steps

  /// One step of dt from x, in place; f: any callable State -> State (the system x' = f(x)), inlined.
  template <class System, class State>
  static void step(System& f, State& x, double dt) {
    const double half = dt / 2.0;
    const State k1 = f(x);
    const State k2 = f(State(x + half * k1));
    const State k3 = f(State(x + half * k2));
    const State k4 = f(State(x + dt * k3));
    x = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
};

}  // namespace sgfpt
