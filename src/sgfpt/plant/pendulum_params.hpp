/// @file
/// The pendulum's parameters, apart from its (Eigen) mathematics: the experiment's
/// configuration holds them without pulling in the plant.
#pragma once

#include <sgfpt/params.hpp>

namespace sgfpt {

/// paper Table I (exact values), over the scalar S: double, or a SIMD batch holding one run's
/// parameters per lane (the batch engine, docs/batch.md).
template <class S = double>
struct PendulumParamsOf {
  S m = S(0.5);  ///< mass (kg)
  S L = S(1.5);  ///< length (m)
  S g = S(9.81);  ///< gravitational acceleration (m/s²)

  /// The descriptor's `plant.params` keys: m > 0, L > 0, g.
  void fields(FieldVisitor& v) {
    v.number("m", m, positive);
    v.number("L", L, positive);
    v.number("g", g);
  }
  /// Member-wise, for tests and round trips.
  bool operator==(const PendulumParamsOf&) const = default;
};
/// The pendulum's parameters of one run.
using PlantParams = PendulumParamsOf<>;

}  // namespace sgfpt
