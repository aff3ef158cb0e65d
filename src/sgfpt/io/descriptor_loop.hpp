// Internal to src/sgfpt/io: reading and writing the non-ideal loop's keys (docs/model.md §17):
// /plant/disturbance, /controller/sensor, /controller/actuator.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/config.hpp>
#include <sgfpt/io/descriptor_reader.hpp>

namespace sgfpt::io::detail {

// /plant/disturbance: n joint objects; step times on the control grid of `period` (null: the
// period is invalid, the grid is not checked).
void read_disturbance(const Object& plant, std::vector<JointDisturbance>& out, std::size_t n,
                      const double* period);
// /controller/sensor and /controller/actuator of n joints.
void read_sensor(const Object& o, SensorConfig& s, std::size_t n);
void read_actuator(const Object& o, ActuatorConfig& a, std::size_t n);

// The resolved objects, for experiment.json (written only when configured).
nlohmann::json disturbance_json(const std::vector<JointDisturbance>& d);
nlohmann::json sensor_json(const SensorConfig& s);
nlohmann::json actuator_json(const ActuatorConfig& a);

// Their fixed keys, for descriptor_key_lists().
std::vector<std::pair<std::string, std::vector<std::string>>> loop_key_lists();

}  // namespace sgfpt::io::detail
