// The descriptor's non-ideal loop keys (docs/model.md §17, docs/descriptor.md): each bad value
// reported at its pointer, and experiment.json (io::to_json) reading back to the same config.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/resolved.hpp>

using namespace sgfpt;
using nlohmann::json;

namespace {

// The one-joint duffing plant under sliding_mode, Euler 1e-4 at T = 1e-3.
json duffing() {
  return json::parse(R"({"name": "loop", "duration": 0.3, "plant": {"kind": "duffing"},
      "trajectory": {"q1": {"terms": [{"amplitude": 0.5, "omega": 1.0}]}},
      "initial_state": {"q": [0.05], "qdot": [0.0]},
      "controller": {"law": "sliding_mode", "model": {"kind": "exact"}},
      "integrator": {"kind": "euler", "step": 1e-4}})");
}

// The issues' pointers of parse_descriptor(j); empty when it is valid.
std::vector<std::string> pointers(const json& j) {
  std::vector<std::string> out;
  try {
    (void)io::parse_descriptor(j);
  } catch (const io::DescriptorError& e) {
    for (const io::Issue& i : e.issues()) out.push_back(i.pointer);
  }
  return out;
}

}  // namespace

TEST(LoopValidation, EachBadValueIsReportedAtItsPointer) {
  struct Case {
    const char* pointer;
    json value;
    const char* expected;
  };
  const Case cases[] = {
      {"/plant/disturbance", json::parse(R"([{"steps": [{"t": 0.0105, "value": 1}]}])"), "/plant/disturbance/0/steps/0/t"},
      {"/plant/disturbance", json::parse(R"([{"steps": [{"t": -0.001, "value": 1}]}])"), "/plant/disturbance/0/steps/0/t"},
      {"/plant/disturbance", json::parse(R"([{"offset": 1}, {"offset": 2}])"), "/plant/disturbance"},
      {"/plant/disturbance", json::parse(R"({"offset": 1})"), "/plant/disturbance"},
      {"/plant/disturbance", json::parse(R"([{"ofset": 1}])"), "/plant/disturbance/0/ofset"},
      {"/plant/disturbance", json::parse(R"([{"terms": [{"amplitude": 1}]}])"), "/plant/disturbance/0/terms/0/omega"},
      {"/controller/sensor", json::parse(R"({"noise": {"q": [-0.1]}})"), "/controller/sensor/noise/q/0"},
      {"/controller/sensor", json::parse(R"({"noise": {"qdot": [0.1, 0.2]}})"), "/controller/sensor/noise/qdot"},
      {"/controller/sensor", json::parse(R"({"noise": {"seed": -1}})"), "/controller/sensor/noise/seed"},
      {"/controller/sensor", json::parse(R"({"noise": {"seed": 9223372036854775808}})"), "/controller/sensor/noise/seed"},
      {"/controller/sensor", json::parse(R"({"noise": {"seed": 1e19}})"), "/controller/sensor/noise/seed"},
      {"/controller/sensor", json::parse(R"({"delay": -1})"), "/controller/sensor/delay"},
      {"/controller/sensor", json::parse(R"({"delay": 1.5})"), "/controller/sensor/delay"},
      {"/controller/sensor", json::parse(R"({"dealy": 1})"), "/controller/sensor/dealy"},
      {"/controller/actuator", json::parse(R"({"saturation": [0]})"), "/controller/actuator/saturation/0"},
      {"/controller/actuator", json::parse(R"({"saturation": [-1]})"), "/controller/actuator/saturation/0"},
      {"/controller/actuator", json::parse(R"({"rate_limit": [0]})"), "/controller/actuator/rate_limit/0"},
      {"/controller/actuator", json::parse(R"({"rate_limit": [1, 2]})"), "/controller/actuator/rate_limit"},
      {"/controller/actuator", json::parse(R"({"limit": [1]})"), "/controller/actuator/limit"},
  };
  for (const Case& c : cases) {
    json j = duffing();
    j[json::json_pointer(c.pointer)] = c.value;
    const std::vector<std::string> p = pointers(j);
    EXPECT_EQ(p, std::vector<std::string>{c.expected}) << c.pointer << " = " << c.value.dump();
  }
  // Near a control instant within 1e-9 of the period is one; the greatest seed is accepted.
  json ok = duffing();
  ok["plant"]["disturbance"] = json::parse(R"([{"steps": [{"t": 0.0100000000001, "value": 1}]}])");
  ok["controller"]["sensor"] = json::parse(R"({"delay": 2, "noise": {"seed": 9223372036854775807, "q": [0.1]}})");
  EXPECT_EQ(pointers(ok), std::vector<std::string>{});
  // 2^63 is refused under the exact bound (not one that prints as 2^63 itself).
  json big = duffing();
  big["controller"]["sensor"] = json::parse(R"({"noise": {"seed": 9223372036854775808}})");
  try {
    (void)io::parse_descriptor(big);
    ADD_FAILURE() << "accepted";
  } catch (const io::DescriptorError& e) {
    EXPECT_EQ(e.issues().at(0).message, "expected an integer in [0, 9223372036854775807], got 9223372036854775808");
  }
}

TEST(LoopValidation, ResolvedDescriptorRoundTrips) {
  json j = duffing();
  j["plant"]["disturbance"] = json::parse(R"([{"offset": 0.1, "terms": [{"amplitude": 0.2, "omega": 3}], "steps": [{"t": 0.05, "value": -1}]}])");
  j["controller"]["sensor"] = json::parse(R"({"delay": 2, "noise": {"seed": 9223372036854775807, "q": [0.001], "ddq": [0.1]}})");
  j["controller"]["actuator"] = json::parse(R"({"saturation": [1.5], "rate_limit": [300]})");
  const ExperimentConfig c = io::parse_descriptor(j);
  const json r = io::to_json(c);
  EXPECT_EQ(io::parse_descriptor(r), c);
  EXPECT_EQ(io::to_json(io::parse_descriptor(r)), r);
  EXPECT_EQ(r["controller"]["sensor"]["noise"]["seed"].get<std::uint64_t>(), 9223372036854775807ULL);
  // No loop keys written back when none were given.
  const json plain = io::to_json(io::parse_descriptor(duffing()));
  EXPECT_FALSE(plain["plant"].contains("disturbance"));
  EXPECT_FALSE(plain["controller"].contains("sensor"));
  EXPECT_FALSE(plain["controller"].contains("actuator"));
}
