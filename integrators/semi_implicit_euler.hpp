// Semi-implicit (symplectic) Euler for a mechanical system x = (q, dq) (SPEC 8):
// dq ← dq + dt ddq(q, dq); q ← q + dt dq(new).
#pragma once

namespace sgfpt {

struct SemiImplicitEuler {
  static constexpr const char* name = "semi_implicit_euler";
  static constexpr int order = 1;

  // The state's first half are positions, its second half their velocities; f(x) returns
  // (dq, ddq), of which only the accelerations are used.
  template <class System, class State>
  static void step(System& f, State& x, double dt) {
    constexpr int n = State::RowsAtCompileTime / 2;
    const State dx = f(x);
    x.template tail<n>() += dt * dx.template tail<n>();
    x.template head<n>() += dt * x.template tail<n>();
  }
};

}  // namespace sgfpt
