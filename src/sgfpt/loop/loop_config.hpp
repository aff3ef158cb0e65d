/// @file
/// The non-ideal loop's configuration (docs/model.md §17): a disturbance torque on the plant,
/// sensors with noise and delay, and actuator limits. All are off unless configured, and a
/// descriptor without them runs exactly as before.
#pragma once

#include <cstdint>
#include <vector>

namespace sgfpt {

/// a sin(omega t + phase) of a disturbance (docs/model.md §17.1).
struct DisturbanceTerm {
  double amplitude = 0.0;  ///< a [N·m]
  double omega = 0.0;  ///< ω [rad/s]
  double phase = 0.0;  ///< φ [rad]
  bool operator==(const DisturbanceTerm&) const = default;  ///< memberwise
};

/// A step of v from control instant t on (docs/model.md §17.1).
struct DisturbanceStep {
  double t = 0.0;  ///< the instant, a control instant t_ks [s]
  double value = 0.0;  ///< v [N·m]
  bool operator==(const DisturbanceStep&) const = default;  ///< memberwise
};

/// The disturbance torque of one joint: offset + sines + steps (docs/model.md §17.1).
struct JointDisturbance {
  double offset = 0.0;  ///< o [N·m]
  std::vector<DisturbanceTerm> terms;  ///< the sine terms
  std::vector<DisturbanceStep> steps;  ///< the steps
  bool operator==(const JointDisturbance&) const = default;  ///< memberwise
};

/// Sensors (docs/model.md §17.2): Gaussian noise on q, dq and the observed response, and a
/// measurement delay of whole control cycles.
struct SensorConfig {
  bool given = false;  ///< the descriptor has a sensor object (written back only then)
  long delay = 0;  ///< d, control cycles
  std::uint64_t seed = 0;  ///< S of the noise generator
  std::vector<double> sigma_q;  ///< σ of q per joint (n zeros: none)
  std::vector<double> sigma_dq;  ///< σ of dq per joint
  std::vector<double> sigma_ddq;  ///< σ of the observed response per joint
  bool operator==(const SensorConfig&) const = default;  ///< memberwise
};

/// Actuator limits (docs/model.md §17.3); empty: no limit of that kind.
struct ActuatorConfig {
  bool given = false;  ///< the descriptor has an actuator object (written back only then)
  std::vector<double> saturation;  ///< Q_max per joint [N·m]
  std::vector<double> rate_limit;  ///< R per joint [N·m/s]
  bool operator==(const ActuatorConfig&) const = default;  ///< memberwise
};

}  // namespace sgfpt
