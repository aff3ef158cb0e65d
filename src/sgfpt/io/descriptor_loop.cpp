#include <sgfpt/io/descriptor_loop.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace sgfpt::io::detail {
namespace {

using nlohmann::json;

constexpr std::string_view kDisturbanceKeys[] = {"offset", "terms", "steps"};
constexpr std::string_view kTermKeys[] = {"amplitude", "omega", "phase"};
constexpr std::string_view kStepKeys[] = {"t", "value"};
constexpr std::string_view kSensorKeys[] = {"delay", "noise"};
constexpr std::string_view kNoiseKeys[] = {"seed", "q", "qdot", "ddq"};
constexpr std::string_view kActuatorKeys[] = {"saturation", "rate_limit"};

// The array at `key` of o as a list of objects (none when absent); an issue when not an array.
std::vector<Object> objects(const Object& o, std::string_view key, std::string_view what) {
  std::vector<Object> out;
  const json* a = o.get(key);
  if (a == nullptr) return out;
  if (!a->is_array()) {
    o.issues().add(o.at(key), "expected an array of " + std::string(what) + ", got " + type_name(*a));
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    Object e(&(*a)[i], o.at(key) + "/" + std::to_string(i), o.issues());
    if (e.is_object()) out.push_back(std::move(e));
  }
  return out;
}

std::vector<std::string> list(std::span<const std::string_view> keys) {
  return {keys.begin(), keys.end()};
}

}  // namespace

void read_disturbance(const Object& plant, std::vector<JointDisturbance>& out, std::size_t n,
                      const double* period) {
  const json* d = plant.get("disturbance");
  if (d == nullptr) return;
  const std::string at = plant.at("disturbance");
  if (!d->is_array() || d->size() != n) {
    plant.issues().add(at, "expected an array of " + std::to_string(n) + " object" +
                               (n == 1 ? "" : "s") + " {offset, terms, steps}, one per joint, got " +
                               (d->is_array() ? "an array of " + std::to_string(d->size()) : type_name(*d)));
    return;
  }
  out.assign(n, JointDisturbance{});
  for (std::size_t j = 0; j < n; ++j) {
    const Object o(&(*d)[j], at + "/" + std::to_string(j), plant.issues());
    if (!o.is_object()) continue;
    o.check_keys(kDisturbanceKeys);
    o.number("offset", out[j].offset);
    for (const Object& t : objects(o, "terms", "terms {amplitude, omega, phase}")) {
      t.check_keys(kTermKeys);
      DisturbanceTerm term;
      t.required_number("amplitude", term.amplitude);
      t.required_number("omega", term.omega);
      t.number("phase", term.phase);
      out[j].terms.push_back(term);
    }
    for (const Object& s : objects(o, "steps", "steps {t, value}")) {
      s.check_keys(kStepKeys);
      DisturbanceStep step;
      const bool t_ok = s.required_number("t", step.t, non_negative);
      s.required_number("value", step.value);
      if (t_ok && period != nullptr) {  // a step acts from a control instant on (§17.1)
        const double k = step.t / *period;
        if (!(std::abs(k - std::round(k)) <= 1e-9))
          s.issues().add(s.at("t"), "a step's time must be a control instant k·T (T = " +
                                        number_text(*period) + " s), got " + number_text(step.t));
      }
      out[j].steps.push_back(step);
    }
  }
}

void read_sensor(const Object& o, SensorConfig& s, std::size_t n) {
  s.sigma_q.assign(n, 0.0);
  s.sigma_dq.assign(n, 0.0);
  s.sigma_ddq.assign(n, 0.0);
  if (!o.is_object()) return;  // absent (or an issue already)
  s.given = true;
  o.check_keys(kSensorKeys);
  o.integer("delay", s.delay, Range{0.0, 1e6});
  const Object noise = o.object("noise");
  noise.check_keys(kNoiseKeys);
  // S in [0, 2^63 − 1]: a value above it is named with the exact bound (as a double the bound
  // would print as 2^63, a range that seems to include the rejected 2^63).
  long seed = 0;
  const json* sv = noise.get("seed");
  if (sv != nullptr && (sv->is_number_unsigned() ? sv->get<std::uint64_t>() > 9223372036854775807ULL
                                                 : sv->is_number_float() && sv->get<double>() >= 0x1p63)) {
    noise.issues().add(noise.at("seed"), "expected an integer in [0, 9223372036854775807], got " + sv->dump());
  } else if (noise.integer("seed", seed, non_negative)) {
    s.seed = static_cast<std::uint64_t>(seed);
  }
  noise.numbers("q", s.sigma_q, n, non_negative);
  noise.numbers("qdot", s.sigma_dq, n, non_negative);
  noise.numbers("ddq", s.sigma_ddq, n, non_negative);
}

void read_actuator(const Object& o, ActuatorConfig& a, std::size_t n) {
  if (!o.is_object()) return;
  a.given = true;
  o.check_keys(kActuatorKeys);
  if (o.has("saturation")) {
    std::vector<double> v(n, 0.0);
    if (o.numbers("saturation", v, n, positive)) a.saturation = v;
  }
  if (o.has("rate_limit")) {
    std::vector<double> v(n, 0.0);
    if (o.numbers("rate_limit", v, n, positive)) a.rate_limit = v;
  }
}

json disturbance_json(const std::vector<JointDisturbance>& d) {
  json out = json::array();
  for (const JointDisturbance& j : d) {
    json terms = json::array(), steps = json::array();
    for (const DisturbanceTerm& t : j.terms)
      terms.push_back({{"amplitude", t.amplitude}, {"omega", t.omega}, {"phase", t.phase}});
    for (const DisturbanceStep& s : j.steps) steps.push_back({{"t", s.t}, {"value", s.value}});
    out.push_back({{"offset", j.offset}, {"terms", terms}, {"steps", steps}});
  }
  return out;
}

json sensor_json(const SensorConfig& s) {
  return {{"delay", s.delay},
          {"noise", {{"seed", s.seed}, {"q", s.sigma_q}, {"qdot", s.sigma_dq}, {"ddq", s.sigma_ddq}}}};
}

json actuator_json(const ActuatorConfig& a) {
  json out = json::object();
  if (!a.saturation.empty()) out["saturation"] = a.saturation;
  if (!a.rate_limit.empty()) out["rate_limit"] = a.rate_limit;
  return out;
}

std::vector<std::pair<std::string, std::vector<std::string>>> loop_key_lists() {
  return {{"/plant/disturbance/i", list(kDisturbanceKeys)},
          {"/plant/disturbance/i/terms/i", list(kTermKeys)},
          {"/plant/disturbance/i/steps/i", list(kStepKeys)},
          {"/controller/sensor", list(kSensorKeys)},
          {"/controller/sensor/noise", list(kNoiseKeys)},
          {"/controller/actuator", list(kActuatorKeys)}};
}

}  // namespace sgfpt::io::detail
