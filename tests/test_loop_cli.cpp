// The non-ideal loop (docs/model.md §17) through the command line: series.csv against an
// independent re-implementation (tests/data/loop/reference.py), experiment.json repeating the
// run, validation errors writing nothing, noisy suites alike on any number of threads and MPI
// ranks, and an open-loop accuracy study under a disturbance.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "suite_test_util.hpp"

using cli_test::fs::path;
using cli_test::quoted;
using cli_test::slurp;
using nlohmann::json;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

// A CSV file: its header and its rows of cells.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const path& file) {
  std::istringstream in(slurp(file));
  Csv c;
  std::string line;
  std::getline(in, line);
  c.header = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

// The descriptor of tests/data/loop/reference.py: duffing (defaults m 1, c 0.3, k −1, k3 1)
// under sliding_mode with the exact model, Euler 1e-4 at T = 1e-3, a disturbance (offset, a
// sine, a step at 0.05 s), sensor noise with a delay of 2, saturation and a rate limit.
json reference_descriptor() {
  return json::parse(R"({"name": "loop_reference", "duration": 0.2,
    "plant": {"kind": "duffing", "disturbance": [{"offset": 0.2,
        "terms": [{"amplitude": 0.5, "omega": 3.0, "phase": 0.1}], "steps": [{"t": 0.05, "value": -0.7}]}]},
    "trajectory": {"q1": {"terms": [{"amplitude": 0.5, "omega": 1.0}]}},
    "initial_state": {"q": [0.05], "qdot": [0.0]},
    "controller": {"law": "sliding_mode", "lambda": 20, "K": [10], "phi": 0.05, "period": 0.001,
        "model": {"kind": "exact"},
        "sensor": {"delay": 2, "noise": {"seed": 7, "q": [0.001], "qdot": [0.02]}},
        "actuator": {"saturation": [1.5], "rate_limit": [300]}},
    "integrator": {"kind": "euler", "step": 1e-4}})");
}

class LoopCli : public cli_test::ScratchTest {};

}  // namespace

TEST_F(LoopCli, SeriesMatchesTheIndependentReimplementation) {
  const path file = write("ref.json", reference_descriptor().dump());
  const cli_test::Result r = sgfpt("run " + quoted(file) + " --out " + quoted(dir_ / "out") + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv got = read_csv(dir_ / "out" / "series.csv");
  const Csv want = read_csv(path(SGFPT_SOURCE_DIR) / "tests/data/loop/reference.csv");
  ASSERT_EQ(want.rows.size(), 200u);
  ASSERT_GE(got.rows.size(), want.rows.size());
  int saturated = 0, rate_limited = 0;
  for (std::size_t c = 0; c < want.header.size(); ++c) {
    const std::size_t g = got.column(want.header[c]);
    for (std::size_t k = 0; k < want.rows.size(); ++k) {
      const double a = std::stod(got.rows[k][g]), b = std::stod(want.rows[k][c]);
      ASSERT_LE(std::abs(a - b), 1e-12 * std::abs(b) + 1e-15)
          << want.header[c] << " at row " << k << ": " << got.rows[k][g] << " vs " << want.rows[k][c];
      if (want.header[c] == "Q1") {
        saturated += std::abs(b) == 1.5;
        if (k > 0) rate_limited += std::abs(b - std::stod(want.rows[k - 1][c])) > 0.3 - 1e-12;
      }
    }
  }
  EXPECT_GT(saturated, 0);  // both limits act in these rows
  EXPECT_GT(rate_limited, 0);

  // experiment.json repeats the run bit for bit.
  const cli_test::Result again =
      sgfpt("run " + quoted(dir_ / "out" / "experiment.json") + " --out " + quoted(dir_ / "again") + " -q");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(dir_ / "again" / "series.csv"), slurp(dir_ / "out" / "series.csv"));
  EXPECT_EQ(slurp(dir_ / "again" / "experiment.json"), slurp(dir_ / "out" / "experiment.json"));
}

TEST_F(LoopCli, InvalidLoopKeysExitTwoAndWriteNothing) {
  struct Case {
    const char* pointer;
    json value;
    const char* message_at;
  };
  const Case cases[] = {
      {"/plant/disturbance/0/steps/0/t", 0.0505, "/plant/disturbance/0/steps/0/t"},
      {"/controller/sensor/noise/q/0", -0.1, "/controller/sensor/noise/q/0"},
      {"/controller/sensor/delay", 0.5, "/controller/sensor/delay"},
      {"/controller/actuator/saturation/0", 0.0, "/controller/actuator/saturation/0"},
      {"/controller/actuator/rate_limit/0", -3.0, "/controller/actuator/rate_limit/0"},
  };
  for (const Case& c : cases) {
    json j = reference_descriptor();
    j[json::json_pointer(c.pointer)] = c.value;
    const path file = write("bad.json", j.dump());
    const cli_test::Result r = sgfpt("run " + quoted(file) + " --out " + quoted(dir_ / "bad_out"));
    EXPECT_EQ(r.status, 2) << c.pointer;
    EXPECT_NE(r.err.find(c.message_at), std::string::npos) << r.err;
    EXPECT_FALSE(cli_test::fs::exists(dir_ / "bad_out")) << c.pointer;
  }
}

namespace {

// A suite of noisy runs: a grid over σ_q and a Monte Carlo block over the noise seed, σ_dq and
// the disturbance's offset.
std::string noisy_suite() {
  json base = reference_descriptor();
  base["duration"] = 0.5;
  base["controller"]["sensor"]["noise"]["ddq"] = {0.05};
  json grid = {{"name", "sigma"}, {"base", base},
               {"parameters", {{"/controller/sensor/noise/q/0", {0.0, 0.001, 0.01}}}}};
  json mc = {{"name", "seed"}, {"base", base}, {"samples", 4}, {"seed", 3},
             {"parameters", {{"/controller/sensor/noise/seed", {{"index", 0}}},
                             {"/controller/sensor/noise/qdot/0", {{"uniform", {0.0, 0.05}}}},
                             {"/plant/disturbance/0/offset", {{"uniform", {-0.3, 0.3}}}}}}};
  return json{{"name", "noisy"}, {"grid", grid}, {"monte_carlo", mc}}.dump();
}

}  // namespace

TEST_F(LoopCli, NoisySuiteIsTheSameOnOneAndTwoThreads) {
  const path suite = write("noisy.suite.json", noisy_suite());
  const cli_test::Result one = sgfpt("suite " + quoted(suite) + " --out " + quoted(dir_ / "j1") + " -j 1 -q");
  ASSERT_EQ(one.status, 0) << one.err;
  const cli_test::Result two = sgfpt("suite " + quoted(suite) + " --out " + quoted(dir_ / "j2") + " -j 2 -q");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(suite_test::compare_dirs(dir_ / "j1", dir_ / "j2"), "");
  // The seeds 0 … 3 of the Monte Carlo block, and different noise makes different runs.
  for (int i = 0; i < 4; ++i) {
    const json e = json::parse(slurp(dir_ / "j1" / ("seed-000" + std::to_string(i)) / "experiment.json"));
    EXPECT_EQ(e["controller"]["sensor"]["noise"]["seed"], i);
  }
  EXPECT_NE(slurp(dir_ / "j1" / "seed-0000" / "series.csv"), slurp(dir_ / "j1" / "seed-0001" / "series.csv"));
  EXPECT_NE(slurp(dir_ / "j1" / "sigma-0000" / "series.csv"), slurp(dir_ / "j1" / "sigma-0002" / "series.csv"));
#ifdef SGFPT_MPIEXEC
  const std::string mpirun = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '") + SGFPT_MPIEXEC +
                             "' --allow-run-as-root --oversubscribe -n 2 '" + SGFPT_EXE + "' ";
  const std::string cmd = mpirun + "suite " + quoted(suite) + " --out " + quoted(dir_ / "mpi") + " -j 1 -q >/dev/null 2>" +
                          quoted(dir_ / "mpi_err.txt");
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(dir_ / "mpi_err.txt");
  EXPECT_EQ(suite_test::compare_dirs(dir_ / "j1", dir_ / "mpi"), "");
#endif
}

// Open loop replays the reference's applied torques under the same disturbance: RK4 at 1e-4 is
// then within 1e-9 of the reference, where leaving out the offset of 0.5 N·m alone would put q
// ~0.25 rad away by t = 1 s.
TEST_F(LoopCli, AccuracyStudyUnderADisturbance) {
  json e = reference_descriptor();
  e["duration"] = 1.0;
  e["plant"]["disturbance"][0]["offset"] = 0.5;
  const json study = {{"name", "loop"}, {"experiment", e},
                      {"candidates", json::parse(R"([{"kind": "euler", "steps": [1e-4, 5e-5]},
                                                      {"kind": "rk4", "steps": [1e-4]}])")}};
  const path file = write("loop.accuracy.json", study.dump());
  const cli_test::Result r = sgfpt("accuracy " + quoted(file) + " --out " + quoted(dir_ / "acc") + " -q --no-timings");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv a = read_csv(dir_ / "acc" / "accuracy.csv");
  ASSERT_EQ(a.rows.size(), 6u);
  const std::size_t label = a.column("integrator"), mode = a.column("mode"), err = a.column("error_max");
  int open = 0;
  for (const auto& row : a.rows) {
    ASSERT_FALSE(row[err].empty()) << row[label] << " " << row[mode];
    if (row[mode] != "open_loop") continue;
    ++open;
    EXPECT_LT(std::stod(row[err]), row[label] == "rk4" ? 1e-9 : 1e-4) << row[label];
  }
  EXPECT_EQ(open, 3);
  const Csv orders = read_csv(dir_ / "acc" / "orders.csv");
  for (const auto& row : orders.rows)
    if (row[0] == "euler" && row[1] == "open_loop") {
      EXPECT_NEAR(std::stod(row[2]), 1.0, 0.1);
    }
}
