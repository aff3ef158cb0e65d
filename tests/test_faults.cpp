// Numerical faults are statuses, never crashes or silent NaN rows (docs/model.md §1, 10; issue 8): a table
// of descriptors that diverge, go singular or leave a sigmoid's domain, each run through
// `sgfpt run`. Each must exit 3 with its status and cause in summary.json, stop at
// t_end = (rows of series.csv) x T < duration, and leave only finite numbers in series.csv and
// summary.json. (The library-level status tests are in test_simulation.cpp, Status.*.)
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct FaultCase {
  std::string name;
  std::function<void(json&)> mutate;  // of experiments/paper/affine_adaptive.json (T = 1e-3 s)
  std::string status, message;        // summary.json's status; its message contains `message`
  double t_min, t_max;                // where the run must stop: t_min <= t_end <= t_max
};

void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.name; }

void positive_a(json& j) { j["controller"]["adaptation"]["A"] = 4.0; }  // docs/model.md §4.1: A < 0
void through_zero(json& j) {  // q1N = 0.5 sin(1.2 t) crosses sin q1 = 0 (H singular)
  j["trajectory"]["q1"] = {{"offset", 0.0}, {"terms", {{{"amplitude", 0.5}, {"omega", 1.2}}}}};
}
std::function<void(json&)> with(std::function<void(json&)> first, json integrator) {
  return [first, integrator](json& j) {
    if (first) first(j);
    j["integrator"] = integrator;
  };
}

const char* kDiverged = "the state is not finite or |dq| > 1e6";

std::vector<FaultCase> fault_cases() {
  const json rk4 = {{"kind", "rk4"}, {"step", 1e-4}};
  const json sie = {{"kind", "semi_implicit_euler"}, {"step", 1e-4}};
  return {
      {"PositiveAEuler", positive_a, "diverged", kDiverged, 1.0, 3.0},
      {"PositiveASemiImplicitEuler", with(positive_a, sie), "diverged", kDiverged, 3.0, 6.0},
      // Λ T = 10: the first cycle's acceleration already throws |dq| past 1e6.
      {"HugeLambda", [](json& j) { j["kinematics"]["lambda"] = 1e4; }, "diverged", kDiverged, 0.0, 0.0},
      {"HugeLambdaRk4", with([](json& j) { j["kinematics"]["lambda"] = 1e4; }, rk4), "diverged",
       kDiverged, 0.0, 0.0},
      {"LargeLambda", [](json& j) { j["kinematics"]["lambda"] = 1e3; }, "diverged", kDiverged, 0.005, 0.05},
      // Driven through q1 = 0 from q(0) = (0.95, -0.05): H22 = m L² sin² q1 -> 0 makes ddq2 blow
      // up, so |dq| passes 1e6 before any evaluation meets |sin q1| < 1e-9: diverged, not singular.
      {"Q1ThroughZeroEuler", through_zero, "diverged", kDiverged, 4.0, 7.0},
      {"Q1ThroughZeroRk4", with(through_zero, rk4), "diverged", kDiverged, 3.0, 6.0},
      {"Q1ThroughZeroSemiImplicitEuler", with(through_zero, sie), "diverged", kDiverged, 8.0, 10.0},
      // Starting on the nominal trajectory (no initial state) starts on sin q1 = 0.
      {"StartsOnQ1Zero", [](json& j) { through_zero(j); j.erase("initial_state"); }, "singular",
       "|sin q1| < 1e-9", 0.0, 0.0},
      {"InitialQ1Pi", [](json& j) { j["initial_state"]["q"] = {M_PI, 0.0}; }, "singular",
       "|sin q1| < 1e-9", 0.0, 0.0},
      // The SUNDIALS path detects it through its own system (the run must not say "diverged").
      {"StartsOnQ1ZeroCvode", with([](json& j) { through_zero(j); j.erase("initial_state"); },
                                   {{"kind", "cvode"}}),
       "singular", "|sin q1| < 1e-9", 0.0, 0.0},
      {"StartsOnQ1ZeroArkode", with([](json& j) { through_zero(j); j.erase("initial_state"); },
                                    {{"kind", "arkode"}}),
       "singular", "|sin q1| < 1e-9", 0.0, 0.0},
      // Fig. 1's F(x) = atanh(tanh(x) - 0.5) + 0.6 is undefined once tanh(x) - 0.5 < -1.
      {"TanhGeneratedLeavesItsDomain",
       [](json& j) { j["controller"]["adaptation"]["sigmoid"] = {{"kind", "tanh_generated"}, {"K", 0.5}, {"D", 0.6}}; },
       "domain_error", "left its domain", 1e-3, 1e-3},
      // SUNDIALS failures are status "diverged" with SUNDIALS' flag in the message.
      {"CvodeMaxStepsOne", with(nullptr, {{"kind", "cvode"}, {"max_steps", 1}}), "diverged",
       "CV_TOO_MUCH_WORK", 0.0, 0.0},
      {"CvodeBdfMaxStepsOne", with(nullptr, {{"kind", "cvode"}, {"method", "bdf"}, {"max_steps", 1}}),
       "diverged", "CV_TOO_MUCH_WORK", 0.0, 0.0},
      {"ArkodeMaxStepsOne", with(nullptr, {{"kind", "arkode"}, {"max_steps", 1}}), "diverged",
       "ARK_TOO_MUCH_WORK", 0.0, 0.0},
      {"ArkodeFixedStepHugeLambda",
       with([](json& j) { j["kinematics"]["lambda"] = 1e4; }, {{"kind", "arkode"}, {"step", 1e-4}}),
       "diverged", kDiverged, 0.0, 0.0},
  };
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Fault : public ::testing::TestWithParam<FaultCase> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sgfpt_fault_" + std::to_string(::getpid()) + "_" + GetParam().name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Every field of series.csv below the header, parsed; fails the test on a non-finite one.
std::vector<std::vector<double>> finite_rows(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      EXPECT_TRUE(end != f.c_str() && *end == '\0' && std::isfinite(v))
          << "row " << rows.size() << ": '" << f << "'";
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST_P(Fault, IsAStatusWithFiniteRowsUpToTheTimeItStopped) {
  const FaultCase& c = GetParam();
  std::ifstream paper(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json");
  json j = json::parse(paper);
  c.mutate(j);
  const double duration = j["duration"].get<double>(), T = 1e-3;
  std::ofstream(dir_ / "e.json") << j.dump(2);
  const fs::path out = dir_ / "out";
  const std::string cmd = std::string("'") + SGFPT_EXE + "' run -q '" + (dir_ / "e.json").string() +
                          "' --out '" + out.string() + "' 2>'" + (dir_ / "err").string() + "'";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 3) << slurp(dir_ / "err");  // a run that ended not ok
  EXPECT_NE(slurp(dir_ / "err").find(c.status), std::string::npos);

  const json s = json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s.at("status"), c.status);
  EXPECT_NE(s.at("message").get<std::string>().find(c.message), std::string::npos) << s.at("message");
  const double t_end = s.at("t_end").get<double>();
  EXPECT_GE(t_end, c.t_min - 1e-12);
  EXPECT_LE(t_end, c.t_max + 1e-12);
  EXPECT_LT(t_end, duration);
  const long steps = s.at("control_steps").get<long>();
  EXPECT_DOUBLE_EQ(t_end, static_cast<double>(steps) * T);  // t_end = t_k, k the failing cycle
  for (const json& v : s.at("final_state")) EXPECT_TRUE(v.is_number() && std::isfinite(v.get<double>())) << s;
  for (const char* m : {"max_abs_error", "rms_error", "iae", "ise", "effort", "max_abs_torque", "torque_variation"})
    for (const json& v : s.at("metrics").at(m)) EXPECT_TRUE(v.is_null() || std::isfinite(v.get<double>())) << s;

  std::string header;
  const auto rows = finite_rows(slurp(out / "series.csv"), header);
  EXPECT_EQ(header.substr(0, 6), "t,q1,q");
  ASSERT_EQ(static_cast<long>(rows.size()), steps);  // rows of cycles 0 .. k-1 (output.every 1)
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 19u) << "row " << k;
    EXPECT_NEAR(rows[k][0], static_cast<double>(k) * T, 1e-12) << "row " << k;
  }
  if (!rows.empty()) {
    EXPECT_LT(rows.back()[0], t_end);
  }
  // the resolved descriptor is there too: the failing run can be repeated
  EXPECT_TRUE(fs::exists(out / "experiment.json"));
}

INSTANTIATE_TEST_SUITE_P(Table, Fault, ::testing::ValuesIn(fault_cases()),
                         [](const auto& p) { return p.param.name; });

// A loose CVODE tolerance is not a fault: CVODE still stops at every t_{k+1} and its error
// control, however loose, keeps the run finite (it ends ok) - the fault is max_steps above.
TEST(FaultNot, FarTooLooseCvodeToleranceStillEndsOk) {
  const fs::path dir = fs::temp_directory_path() / ("sgfpt_fault_loose_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream paper(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json");
  json j = json::parse(paper);
  j["duration"] = 1.0;
  j["integrator"] = {{"kind", "cvode"}, {"rtol", 10.0}, {"atol", 10.0}};
  std::ofstream(dir / "e.json") << j.dump();
  const std::string cmd = std::string("'") + SGFPT_EXE + "' run -q '" + (dir / "e.json").string() +
                          "' --out '" + (dir / "out").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(json::parse(slurp(dir / "out" / "summary.json")).at("status"), "ok");
  fs::remove_all(dir);
}

}  // namespace
