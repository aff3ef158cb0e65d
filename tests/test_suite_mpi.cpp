// `mpirun -n 2 sgfpt suite ...` writes the same DIR as the threaded run (built with SGFPT_MPI).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "signal_test_util.hpp"
#include "suite_test_util.hpp"

using suite_test::TempDir;

namespace {

// A grid (A = 4 and lambda = 16 diverge) and a Monte Carlo of runs of `duration` s, after `experiments`.
std::string suite_text(double duration, const std::string& experiments = "") {
  return R"({"name": "m", )" + experiments + R"("grid": {"base": )" + suite_test::quick_base(duration, 10) +
         R"(, "parameters": {"/controller/adaptation/A": [-2, -8, 4], "/kinematics/lambda": [2, 4, 16]}},
      "monte_carlo": {"base": )" + suite_test::quick_base(duration, 10) + R"(, "samples": 8, "seed": 3,
      "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}}}})";
}

#ifdef SGFPT_MPIEXEC
// `mpirun -n ranks sgfpt ` (as root in CI).
std::string mpirun(int ranks) {
  return std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '") + SGFPT_MPIEXEC +
         "' --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) + " '" + SGFPT_EXE + "' ";
}
#endif

}  // namespace

TEST(SuiteMpi, TwoRanksWriteTheSameDirectoryAsThreads) {
#ifndef SGFPT_MPIEXEC
  GTEST_SKIP() << "built without SGFPT_MPI";
#else
  TempDir t("suite_mpi");
  suite_test::write_text(t / "m.suite.json", suite_text(2.0));
  const std::string suite = (t / "m.suite.json").string();
  const auto threads = suite_test::sgfpt("suite " + suite + " --out " + (t / "threads").string() + " -j 2 -q", t.path);
  ASSERT_EQ(threads.code, 3) << threads.err;  // A = 4 and lambda = 16 diverge
  const std::string mpirun = ::mpirun(2);
  const std::string cmd = mpirun + "suite " + suite + " --out " + (t / "mpi").string() + " -j 1 2>'" +
                          (t / "mpi_err.txt").string() + "' >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << suite_test::read_text(t / "mpi_err.txt");
  EXPECT_EQ(suite_test::compare_dirs(t / "threads", t / "mpi"), "");
  // compare_dirs compares every file; stats.csv (bootstrap intervals included) is one of them.
  EXPECT_TRUE(suite_test::fs::exists(t / "mpi/stats.csv"));
  EXPECT_EQ(suite_test::read_text(t / "threads/stats.csv"), suite_test::read_text(t / "mpi/stats.csv"));
  // Two threads in the worker rank as well.
  const std::string cmd2 = mpirun + "suite " + suite + " --out " + (t / "mpi2").string() + " -j 2 -q 2>/dev/null >/dev/null";
  (void)std::system(cmd2.c_str());
  EXPECT_EQ(suite_test::compare_dirs(t / "threads", t / "mpi2"), "");
#endif
}

// --engine batch over ranks: rank 0 makes the batches from run indices, as a single process
// does, and hands them out whole, so two worker ranks write the bytes of one threaded process
// (the tuner's runs included: their digits depend on the batch, not on who ran it).
TEST(SuiteMpi, BatchesOverRanksWriteTheSameDirectoryAsThreads) {
#ifndef SGFPT_MPIEXEC
  GTEST_SKIP() << "built without SGFPT_MPI";
#else
  TempDir t("suite_mpi_batch");
  std::string cvode = suite_test::quick_base(1.0, 10);
  cvode.replace(cvode.find(R"({"kind": "euler", "step": 1e-4})"), 31, R"({"kind": "cvode"})");
  cvode.replace(cvode.find("quick"), 5, "cvode");
  suite_test::write_text(t / "m.suite.json", suite_text(1.0, R"("experiments": [)" + cvode + "], "));
  const std::string suite = (t / "m.suite.json").string();
  const auto threads = suite_test::sgfpt("suite " + suite + " --engine batch --out " + (t / "threads").string() + " -j 2 -q", t.path);
  ASSERT_EQ(threads.code, 3) << threads.err;  // A = 4 and lambda = 16 diverge
  const std::string cmd = mpirun(3) + "suite " + suite + " --engine batch --out " + (t / "mpi").string() + " -j 1 2>'" +
                          (t / "mpi_err.txt").string() + "' >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << suite_test::read_text(t / "mpi_err.txt");
  const std::string err = suite_test::read_text(t / "mpi_err.txt");
  EXPECT_NE(err.find("m: 17 runs on the batch engine"), std::string::npos) << err;
  EXPECT_NE(err.find(", 1 on the scalar engine (the first: cvode"), std::string::npos) << err;
  EXPECT_EQ(suite_test::compare_dirs(t / "threads", t / "mpi"), "");
  // The batch engine's digits, not the scalar engine's: its provenance says so in every batched run.
  EXPECT_NE(suite_test::read_text(t / "mpi/grid-0000/summary.json").find(R"("engine": "batch ()"), std::string::npos);
#endif
}

// SIGTERM to the ranks (as a batch scheduler signals a job's tasks) while they validate a suite
// of 10^6 runs, a minute's work: each stops at its next run, they agree on it, rank 0 says so
// once, and nothing is written.
TEST(SuiteMpi, SigtermStopsTheRanksWhileTheyValidate) {
#ifndef SGFPT_MPIEXEC
  GTEST_SKIP() << "built without SGFPT_MPI";
#else
  TempDir t("suite_mpi_signal");
  nlohmann::json values = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) values.push_back(2.0 + 0.001 * i);
  const nlohmann::json big = {{"name", "big"},
                              {"grid", {{"name", "g"}, {"base", nlohmann::json::parse(suite_test::quick_base(0.05, 1000))},
                                        {"parameters", {{"/kinematics/lambda", values}, {"/controller/adaptation/A", values}}}}}};
  suite_test::write_text(t / "big.suite.json", big.dump());
  signal_test::Child c("env " + mpirun(2) + "suite big.suite.json --out out -q", t.path);
  std::vector<pid_t> ranks;
  ASSERT_TRUE(signal_test::eventually([&] {
    ranks = signal_test::children_of(c.pid);
    return ranks.size() == 2 && signal_test::cpu_seconds(ranks[0]) >= 0.3 && signal_test::cpu_seconds(ranks[1]) >= 0.3;
  }));
  for (const pid_t r : ranks) ::kill(r, SIGTERM);
  EXPECT_NE(c.wait_for(10.0), -1);  // mpirun's own code: it says a rank exited with 143
  for (const pid_t r : ranks)  // a rank that ignored the signal outlives a killed mpirun
    if (!signal_test::stat_fields(r).empty()) ::kill(r, SIGKILL);
  const std::string err = suite_test::read_text(c.err);
  EXPECT_NE(err.find("interrupted by SIGTERM: suite big stopped while its runs were validated"), std::string::npos) << err;
  EXPECT_FALSE(suite_test::fs::exists(t / "out"));
#endif
}

namespace {

// A tune over the plant's mass (4 scenarios of `duration` s), Λ tuned by `kind` with `evaluations`.
std::string tune_text(const std::string& kind, int evaluations, double duration = 1.0) {
  return R"({"name": "t", "scenarios": {"name": "plants", "grid": {"base": )" + suite_test::quick_base(duration, 1000) +
         R"(, "parameters": {"/plant/m": [0.45, 0.5, 0.55, 0.6]}}},
      "parameters": {"/kinematics/lambda": {"low": 2, "high": 30, "scale": "log"}},
      "objective": {"metric": "max_abs_error"},
      "optimizer": {"kind": ")" + kind + R"(", "evaluations": )" + std::to_string(evaluations) + "}}";
}

}  // namespace

// `mpirun sgfpt tune`: each rank runs its share of an evaluation's scenarios and every rank gets
// all the rows, so two or three ranks write one process's history.csv and best.json, on either
// engine; a refused DIR is said once and every rank stops (no rank left waiting).
TEST(TuneMpi, RanksWriteTheHistoryOfOneProcess) {
#ifndef SGFPT_MPIEXEC
  GTEST_SKIP() << "built without SGFPT_MPI";
#else
  TempDir t("tune_mpi");
  suite_test::write_text(t / "t.json", tune_text("sbplx", 12));
  for (const std::string engine : {"scalar", "batch"}) {
    SCOPED_TRACE(engine);
    const auto one = suite_test::sgfpt("tune " + (t / "t.json").string() + " --out " + (t / ("one_" + engine)).string() +
                                           " -q -j 1 --engine " + engine, t.path);
    ASSERT_EQ(one.code, 0) << one.err;
    for (const int ranks : {2, 3}) {
      const std::string out = (t / (engine + std::to_string(ranks))).string();
      const int status = std::system((mpirun(ranks) + "tune " + (t / "t.json").string() + " --out " + out + " -q -j 1 --engine " +
                                      engine + " >/dev/null 2>&1").c_str());
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 0);
      for (const char* f : {"history.csv", "best.json", "tuned.suite.json"})
        EXPECT_EQ(suite_test::read_text(t / (engine + std::to_string(ranks)) / f), suite_test::read_text(t / ("one_" + engine) / f))
            << f << " on " << ranks << " ranks";
    }
  }
  signal_test::Child c("env " + mpirun(2) + "tune t.json --out scalar2 -q", t.path);
  const int code = c.wait_for(60.0);
  EXPECT_NE(code, -1) << "a rank was left waiting";
  EXPECT_NE(code, 0);
  const std::string err = suite_test::read_text(c.err);
  const auto first = err.find("scalar2 exists");
  ASSERT_NE(first, std::string::npos) << err;
  EXPECT_EQ(err.find("scalar2 exists", first + 1), std::string::npos) << "said by one rank only: " << err;
#endif
}

// SIGTERM to the ranks during a tune: they stop at the same evaluation, history.csv keeps what
// was evaluated, and a resume over ranks ends with one process's bytes.
TEST(TuneMpi, SigtermStopsTheRanksAndResumeEndsAsOneProcess) {
#ifndef SGFPT_MPIEXEC
  GTEST_SKIP() << "built without SGFPT_MPI";
#else
  TempDir t("tune_mpi_signal");
  suite_test::write_text(t / "t.json", tune_text("grid", 400, 3.0));  // the grid spends its budget: ~2 s of CPU
  const auto one = suite_test::sgfpt("tune " + (t / "t.json").string() + " --out " + (t / "one").string() + " -q -j 2", t.path);
  ASSERT_EQ(one.code, 0) << one.err;
  const std::string whole = suite_test::read_text(t / "one/history.csv");
  signal_test::Child c("env " + mpirun(2) + "tune t.json --out out -q -j 1", t.path);
  std::vector<pid_t> ranks;
  ASSERT_TRUE(signal_test::eventually([&] {
    ranks = signal_test::children_of(c.pid);
    return ranks.size() == 2 && signal_test::cpu_seconds(ranks[0]) >= 0.3 && signal_test::cpu_seconds(ranks[1]) >= 0.3;
  }));
  for (const pid_t r : ranks) ::kill(r, SIGTERM);
  EXPECT_NE(c.wait_for(20.0), -1);
  for (const pid_t r : ranks)
    if (!signal_test::stat_fields(r).empty()) ::kill(r, SIGKILL);
  const std::string kept = suite_test::read_text(t / "out/history.csv");
  ASSERT_LT(kept.size(), whole.size()) << "the tune ended before the signal: make it longer";
  EXPECT_EQ(whole.substr(0, kept.size()), kept);
  const int status = std::system((mpirun(2) + "tune " + (t / "t.json").string() + " --out " + (t / "out").string() +
                                  " --resume -q -j 1 >/dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(suite_test::read_text(t / "out/history.csv"), whole);
  EXPECT_EQ(suite_test::read_text(t / "out/best.json"), suite_test::read_text(t / "one/best.json"));
#endif
}

// SIGTERM to the ranks while they read a tune of 20 000 scenarios (seconds of checks): each stops
// there (the hand-over to sgfpt-mpi comes first, so no signal is lost with an exec), nothing is
// written. And --engine batch over ranks of different SIMD targets is refused before DIR.
TEST(TuneMpi, SigtermWhileTheRanksReadTheTuneStopsThemAndTargetsMustAgree) {
#ifndef SGFPT_MPIEXEC
  GTEST_SKIP() << "built without SGFPT_MPI";
#else
  TempDir t("tune_mpi_read");
  nlohmann::json tune = nlohmann::json::parse(tune_text("bobyqa", 3));
  tune["scenarios"] = {{"name", "many"},
                       {"monte_carlo", {{"name", "mc"}, {"base", nlohmann::json::parse(suite_test::quick_base(0.01, 1000))},
                                        {"samples", 20000}, {"seed", 1}, {"parameters", {{"/plant/m", {{"uniform", {0.4, 0.6}}}}}}}}};
  suite_test::write_text(t / "big.json", tune.dump());
  signal_test::Child c("env " + mpirun(2) + "tune big.json --out out -q", t.path);
  std::vector<pid_t> ranks;
  ASSERT_TRUE(signal_test::eventually([&] {
    ranks = signal_test::children_of(c.pid);
    return ranks.size() == 2 && signal_test::cpu_seconds(ranks[0]) >= 0.3 && signal_test::cpu_seconds(ranks[1]) >= 0.3;
  }));
  for (const pid_t r : ranks) ::kill(r, SIGTERM);
  EXPECT_NE(c.wait_for(15.0), -1) << "the ranks went on";
  for (const pid_t r : ranks)
    if (!signal_test::stat_fields(r).empty()) ::kill(r, SIGKILL);
  const std::string err = suite_test::read_text(c.err);
  EXPECT_NE(err.find("interrupted by SIGTERM"), std::string::npos) << err;
  EXPECT_FALSE(suite_test::fs::exists(t / "out"));

  suite_test::write_text(t / "t.json", tune_text("sbplx", 4));
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '" + std::string(SGFPT_MPIEXEC) +
                          "' --allow-run-as-root --oversubscribe ";
  const std::string rank = " '" + std::string(SGFPT_EXE) + "' tune t.json --out mixed --engine batch -q";
  const std::string cmd = "cd '" + t.path.string() + "' && " + env + "-n 1 -x SGFPT_BATCH_TARGET=sse2" + rank +
                          " : -n 1 -x SGFPT_BATCH_TARGET=fma3+avx2" + rank + " 2>'" + (t / "mixed.err").string() + "' >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const std::string mixed = suite_test::read_text(t / "mixed.err");
  if (mixed.find("is not a batch target this CPU runs") != std::string::npos) GTEST_SKIP() << "this CPU has no AVX2";
  EXPECT_EQ(WEXITSTATUS(status), 2) << mixed;
  EXPECT_NE(mixed.find("needs one SIMD target on every rank"), std::string::npos) << mixed;
  EXPECT_FALSE(suite_test::fs::exists(t / "mixed"));
#endif
}
