// `sgfpt suite --engine batch` end to end (issue 20, docs/batch.md): the same bytes for -j 1 and
// -j 2 and after a --resume, the runs outside the batch engine's scope counted and run by the
// scalar engine, and every run's files of the scalar engine's form: the same experiment.json,
// series columns and rows, statuses, messages and counts, metrics within 1e-12 relative (no tuner;
// the law slotine_li run lane by lane beside the plants on batches; a noise study of disturbed,
// saturated runs).
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "suite_test_util.hpp"

using suite_test::TempDir;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// fully soft SGFPT without the tuner (not chaotic).
std::string base(const std::string& name = "b", const std::string& integrator = R"({"kind": "euler", "step": 1e-4})") {
  return R"({"name": ")" + name + R"(", "duration": 1.5,
   "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                  "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
   "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
   "controller": {"model": {"kind": "fully_soft"},
                  "adaptation": {"kind": "sgfpt", "A": -8.0, "tuner": {"kind": "none"}}},
   "integrator": )" + integrator + R"(, "metrics": {"from": 0.5}, "output": {"every": 10}})";
}

std::string suite_text() {
  // A run of slotine_li (its law lane by lane), one the batch engine does not take (cvode); a grid of two structures
  // (A = -2, -8: one batch each), the noise study and a Monte Carlo of 9 plants (batches of the lanes' width).
  // A noise study (a seed per run) on disturbed plants with saturated torques: one batch structure.
  json noisy = json::parse(base());
  noisy["plant"] = json::parse(R"({"disturbance": [{"offset": 0.1, "terms": [{"amplitude": 0.3, "omega": 6.0}]},
                                                    {"steps": [{"t": 0.5, "value": -0.2}]}]})");
  noisy["controller"]["sensor"] = json::parse(R"({"delay": 1, "noise": {"seed": 0, "q": [1e-4, 1e-4], "ddq": [0.01, 0.01]}})");
  noisy["controller"]["actuator"] = json::parse(R"({"saturation": [8.0, 8.0], "rate_limit": [3000.0, 3000.0]})");
  json slotine = json::parse(base("slotine"));
  slotine["controller"] = json::parse(R"({"law": "slotine_li", "model": {"kind": "analytic"}, "gamma": [0.3, 0.7]})");
  return R"({"name": "batched", "experiments": [)" + slotine.dump() + ", " + base("cvode", R"({"kind": "cvode"})") +
         R"(], "grid": [{"name": "g", "base": )" + base() + R"(, "parameters": {"/controller/adaptation/A": [-2, -8]}},
    {"name": "noisy", "base": )" + noisy.dump() + R"(, "parameters": {"/controller/sensor/noise/seed": [1, 2, 3, 4, 5]}}],
    "monte_carlo": {"name": "mc", "base": )" + base() + R"(, "samples": 9, "seed": 5,
      "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}, "/plant/L": {"uniform": [1.2, 1.8]},
                     "/initial_state/q/0": {"uniform": [0.9, 1.0]}}}})";
}

json read_json(const fs::path& p) { return json::parse(suite_test::read_text(p)); }

bool close(double a, double b) { return a == b || std::fabs(a - b) <= 1e-12 * std::fabs(b); }

}  // namespace

TEST(SuiteBatch, SameBytesForOneAndTwoThreadsAndAfterAResume) {
  TempDir t("suite_batch");
  suite_test::write_text(t / "s.suite.json", suite_text());
  const std::string suite = "suite " + (t / "s.suite.json").string() + " --engine batch --out ";
  const auto a = suite_test::sgfpt(suite + (t / "j1").string() + " -j 1", t.path);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.err.find("batched: 17 runs on the batch engine"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find(", 1 on the scalar engine (the first: cvode: integrator 'cvode'"), std::string::npos) << a.err;
  const auto b = suite_test::sgfpt(suite + (t / "j2").string() + " -j 2 -q", t.path);
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(b.err, "");
  EXPECT_EQ(suite_test::compare_dirs(t / "j1", t / "j2"), "");
  // Two runs gone (as a killed suite leaves them): --resume redoes them in batches of their own.
  fs::remove_all(t / "j2/mc-0003");
  fs::remove_all(t / "j2/g-0001");
  fs::remove(t / "j2/summary.csv");
  const auto r = suite_test::sgfpt(suite + (t / "j2").string() + " --resume", t.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("batched: 2 runs on the batch engine"), std::string::npos) << r.err;
  EXPECT_EQ(suite_test::compare_dirs(t / "j1", t / "j2"), "");
}

TEST(SuiteBatch, EveryRunHasTheScalarEnginesFiles) {
  TempDir t("suite_batch_form");
  suite_test::write_text(t / "s.suite.json", suite_text());
  const auto s = suite_test::sgfpt("suite " + (t / "s.suite.json").string() + " --out " + (t / "s").string() + " -q", t.path);
  ASSERT_EQ(s.code, 0) << s.err;
  const auto b = suite_test::sgfpt("suite " + (t / "s.suite.json").string() + " --out " + (t / "b").string() + " -q --engine batch", t.path);
  ASSERT_EQ(b.code, 0) << b.err;
  ASSERT_EQ(suite_test::files_below(t / "s"), suite_test::files_below(t / "b"));
  for (const std::string& f : suite_test::files_below(t / "s")) {
    SCOPED_TRACE(f);
    const fs::path name = fs::path(f).filename();
    if (name == "experiment.json") {
      EXPECT_EQ(suite_test::read_text(t / "s" / f), suite_test::read_text(t / "b" / f));
    }
    if (name == "series.csv") {
      const std::string x = suite_test::read_text(t / "s" / f), y = suite_test::read_text(t / "b" / f);
      EXPECT_EQ(x.substr(0, x.find('\n')), y.substr(0, y.find('\n')));  // the columns
      EXPECT_EQ(std::count(x.begin(), x.end(), '\n'), std::count(y.begin(), y.end(), '\n'));
    }
    if (name != "summary.json") continue;
    const json x = read_json(t / "s" / f), y = read_json(t / "b" / f);
    for (const char* key : {"name", "status", "message", "t_end", "control_steps", "integrator"}) EXPECT_EQ(x[key], y[key]) << key;
    EXPECT_EQ(x["metrics"]["samples"], y["metrics"]["samples"]);
    for (const char* key : {"max_abs_error", "rms_error", "iae", "ise", "effort", "max_abs_torque", "torque_variation"})
      for (std::size_t j = 0; j < x["metrics"][key].size(); ++j)
        EXPECT_TRUE(close(y["metrics"][key][j].get<double>(), x["metrics"][key][j].get<double>()))
            << key << " " << y["metrics"][key][j] << " vs " << x["metrics"][key][j];
    for (std::size_t i = 0; i < x["final_state"].size(); ++i)
      EXPECT_TRUE(close(y["final_state"][i].get<double>(), x["final_state"][i].get<double>())) << "final_state " << i;
  }
}

TEST(SuiteBatch, AnUnknownEngineIsExitTwo) {
  TempDir t("suite_batch_bad");
  suite_test::write_text(t / "s.suite.json", suite_text());
  const auto r = suite_test::sgfpt("suite " + (t / "s.suite.json").string() + " --out " + (t / "o").string() + " --engine gpu", t.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--engine"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t / "o"));
}
