// The baseline guard: one run of each baseline law on each plant (euler, 1e-4 s per 1e-3 s
// period, Q held, 1000 cycles) must end bit for bit where an independent re-implementation of
// docs/model.md §2, §14–16 with the evaluation orders given there ends (the values below in hex:
// tests/data/baseline_guard/reference.py --guard cases.json prints them). Parameters are no powers of two, so that a change
// of any product's or sum's order in a plant, a regressor, a law or a metric changes the last
// bits of the final state or of the metrics. A build with -march=native may contract
// multiply-adds into FMAs and is exempt (none of our presets is).
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/simulation.hpp>

namespace {

using nlohmann::json;

const char* const kArmTrajectory =
    R"({"q1":{"offset":0.5235987755982988,"terms":[{"amplitude":0.5235987755982988,)"
    R"("omega":6.283185307179586,"phase":-1.5707963267948966}]},)"
    R"("q2":{"offset":0.7853981633974483,"terms":[{"amplitude":0.7853981633974483,)"
    R"("omega":6.283185307179586,"phase":-1.5707963267948966},{"amplitude":0.1,"omega":3.1,)"
    R"("phase":0.3}]}})";
const char* const kOneJointTrajectory =
    R"({"q1":{"offset":0.2,"terms":[{"amplitude":1.1,"omega":1.3,"phase":0.4},)"
    R"({"amplitude":0.2,"omega":5.0}]}})";
const char* const kPendulumTrajectory =
    R"({"q1":{"offset":0.9,"terms":[{"amplitude":0.3,"omega":1.2,"phase":0.0}]},)"
    R"("q2":{"offset":0.0,"terms":[{"amplitude":0.5,"omega":0.9,"phase":0.0}]}})";

struct Guarded {
  const char* name;
  const char* plant;
  const char* trajectory;
  const char* initial_state;  // "null": the run starts on the trajectory (2.4)
  const char* controller;
  double from;
  std::vector<double> final_state, iae, effort, torque_variation;
};

const Guarded kCases[] = {
    {"arm_sl", R"({"kind":"two_link_arm","me":2.4})", kArmTrajectory,
     R"({"q":[0.1,-0.2],"qdot":[0.3,0.0]})",
     R"({"law":"slotine_li","period":0.001,"model":{"kind":"analytic","me":1.7,"Ie":0.3},)"
     R"("lambda":15.0,"KD":[80.0,120.0],"gamma":[0.03,0.05,0.1,0.3]})",
     0.5,
     {-0x1.e1b06c6a77622p-8, -0x1.bd7b00f4725e7p-6, -0x1.232e70454b683p-4, -0x1.38f6afea393a6p-2},
     {0x1.b37be004771e4p-10, 0x1.c56dc69f4957fp-12},
     {0x1.4eec6ac9def6cp+13, 0x1.652ebdcb019d1p+10},
     {0x1.7e5fe759b6026p+8, 0x1.34ff61cb6a5e3p+7}},
    {"arm_sm", R"({"kind":"two_link_arm","me":2.4})", kArmTrajectory,
     R"({"q":[0.1,-0.2],"qdot":[0.3,0.0]})",
     R"({"law":"sliding_mode","period":0.001,"model":{"kind":"analytic","me":1.7,)"
     R"("lce":0.55},"lambda":12.0,"K":[8.0,15.0],"phi":0.03})",
     0.5,
     {0x1.6c48859714fc5p-5, -0x1.24da3fb320d2fp-5, -0x1.699a441d26312p-1, -0x1.ab6b23c4fc288p-2},
     {0x1.0f442d204ee75p-4, 0x1.cf4464ef584fcp-7},
     {0x1.553497b31b90dp+13, 0x1.806cc7839d9e0p+10},
     {0x1.1ffbad2849758p+9, 0x1.e1c9d5a5c6d22p+7}},
    {"duf_sl", R"({"kind":"duffing","c":0.25,"k3":1.3})", kOneJointTrajectory,
     R"({"q":[-0.5],"qdot":[0.1]})",
     R"({"law":"slotine_li","period":0.001,"model":{"kind":"analytic","k3":1.5,"m":0.8},)"
     R"("gamma":[1.0,2.0,3.0,4.0]})",
     0.25,
     {0x1.19b265dd5856bp+0, 0x1.f0bff097760c9p-4},
     {0x1.db0af0f6649e4p-10},
     {0x1.887d33388ff6bp+3},
     {0x1.c9a1ff58dd8fep+3}},
    {"duf_sm", R"({"kind":"duffing","k":-1.2,"k3":0.9})", kOneJointTrajectory,
     R"(null)",
     R"({"law":"sliding_mode","period":0.001,"model":{"kind":"analytic","k3":0.7,"c":0.1},)"
     R"("K":[20.0]})",
     0.25,
     {0x1.19587eb3bd2a3p+0, 0x1.978f5e7f698f4p-4},
     {0x1.eda766e854187p-16},
     {0x1.51dc9d18c419cp+3},
     {0x1.2c645224651b4p+3}},
    {"vdp_sl", R"({"kind":"van_der_pol","mu":1.7})", kOneJointTrajectory,
     R"({"q":[-0.5],"qdot":[0.1]})",
     R"({"law":"slotine_li","period":0.001,"model":{"kind":"analytic","mu":1.3},)"
     R"("gamma":[0.5,2.0,1.0]})",
     0.25,
     {0x1.197b99f3dd949p+0, 0x1.8b4b4bcf3fb3bp-4},
     {0x1.9be2b06fc0386p-10},
     {0x1.52382fdf3e125p+3},
     {0x1.94ffa6bd4f123p+3}},
    {"vdp_sm", R"({"kind":"van_der_pol","mu":1.7,"k":1.1})", kOneJointTrajectory,
     R"({"q":[-0.5],"qdot":[0.1]})",
     R"({"law":"sliding_mode","period":0.001,"model":{"kind":"analytic","k":1.9,"mu":1.3}})",
     0.25,
     {0x1.6c587050821d8p-2, 0x1.3e020f06f2887p-1},
     {0x1.67d0f4a963d77p-1},
     {0x1.224a0b0573e28p+4},
     {0x1.8d81cf6f79567p+3}},
    {"pe_sl_analytic", R"({"m":0.5,"L":1.5,"g":9.81})", kPendulumTrajectory,
     R"({"q":[0.95,-0.05],"qdot":[0.0,0.0]})",
     R"({"law":"slotine_li","period":0.001,"model":{"kind":"analytic","m":0.6,"g":9.0},)"
     R"("gamma":[0.3,0.7]})",
     0.3,
     {0x1.2dc7b0b4ce08bp+0, 0x1.912072c104ba1p-2, 0x1.0b173f4cbb652p-3, 0x1.1e85787203887p-2},
     {0x1.1aa30363860b6p-11, 0x1.7afe746c81428p-16},
     {0x1.aa605d7ec556fp+4, 0x1.02d640704c5a7p-6},
     {0x1.5761c676c71b0p-2, 0x1.3bf0e0fdd517dp-2}},
    {"pe_sm_analytic", R"({"m":0.5,"L":1.5,"g":9.81})", kPendulumTrajectory,
     R"({"q":[0.95,-0.05],"qdot":[0.0,0.0]})",
     R"({"law":"sliding_mode","period":0.001,"model":{"kind":"analytic","m":0.6,"g":9.0}})",
     0.3,
     {0x1.2dcfed8a914b5p+0, 0x1.911fb481ea09ap-2, 0x1.0b15cb4870935p-3, 0x1.1e82aac0d407ap-2},
     {0x1.d477c87c6fa26p-12, 0x1.75373bb2ab56cp-13},
     {0x1.aa798a8fa73c5p+4, 0x1.c9c148f603d43p-5},
     {0x1.5c5999336f8e0p-2, 0x1.7efdb6eef56fbp+0}},
};

json descriptor(const Guarded& g) {
  json d = {{"name", g.name}, {"duration", 1.0}, {"plant", json::parse(g.plant)},
            {"trajectory", json::parse(g.trajectory)}, {"controller", json::parse(g.controller)},
            {"integrator", {{"kind", "euler"}, {"step", 1e-4}}}, {"metrics", {{"from", g.from}}}};
  if (const json init = json::parse(g.initial_state); !init.is_null()) d["initial_state"] = init;
  return d;
}

// The test's name in ctest's list, instead of the parameter's bytes.
void PrintTo(const Guarded& g, std::ostream* os) { *os << g.name; }

class BaselineGuard : public ::testing::TestWithParam<Guarded> {};

TEST_P(BaselineGuard, EndsBitForBitWhereTheIndependentImplementationEnds) {
  const Guarded& g = GetParam();
  sgfpt::Simulation sim(sgfpt::io::parse_descriptor(descriptor(g)));
  const sgfpt::RunSummary s = sim.run(nullptr);
  ASSERT_EQ(s.status, sgfpt::RunStatus::ok) << s.message;
  EXPECT_EQ(s.control_steps, 1000);
  // EXPECT_EQ on doubles: equal bits (none of these is a zero or a NaN).
  EXPECT_EQ(s.final_state, g.final_state);
  EXPECT_EQ(s.iae, g.iae);
  EXPECT_EQ(s.effort, g.effort);
  EXPECT_EQ(s.torque_variation, g.torque_variation);
}

INSTANTIATE_TEST_SUITE_P(Baselines, BaselineGuard, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
