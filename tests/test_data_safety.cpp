// Data safety end to end: what `--force` may replace, replacing without deleting first, signals,
// the suite lock, resume against changed inputs, names and sizes. Each test reproduces one way a
// careless or hostile invocation used to destroy or corrupt data, inside its own temporary
// directory.
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include "signal_test_util.hpp"
#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = sgfpt::io;
using suite_test::read_text;
using suite_test::write_text;

const fs::path kSource = SGFPT_SOURCE_DIR;

// `sgfpt ARGS` run by the shell in `cwd`, stderr captured.
suite_test::Result sh(const std::string& args, const fs::path& cwd, const std::string& env = "") {
  const fs::path err = cwd / "stderr.txt";
  const std::string cmd = "cd '" + cwd.string() + "' && " + env + " '" + SGFPT_EXE + "' " + args +
                          " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  suite_test::Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err);
  std::error_code ec;
  fs::remove(err, ec);
  return r;
}

using signal_test::eventually;

// A background `sgfpt ARGS`, stderr to CWD/child.err.
signal_test::Child child(const std::string& args, const fs::path& cwd) { return signal_test::Child::sgfpt(args, cwd); }

std::vector<std::string> entries(const fs::path& d) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool has_temporary(const fs::path& d) {
  for (const std::string& e : entries(d))
    if (io::is_temporary_name(e)) return true;
  return false;
}

// A run directory below `d` with a summary.json (a complete suite run).
bool has_complete_run(const fs::path& d) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.is_directory() && fs::exists(e.path() / "summary.json")) return true;
  return false;
}

// A fully soft adaptive run of `duration` s writing every `every`-th cycle; a 1000 s run takes
// about 0.4 s in Release.
std::string descriptor(double duration, int every) { return suite_test::quick_base(duration, every); }

std::string grid_suite(const std::string& name, double duration, int runs) {
  std::string values;
  for (int i = 0; i < runs; ++i) values += (i ? ", " : "") + std::to_string(2 + i);
  return R"({"name": ")" + name + R"(", "grid": {"name": "g", "base": )" + descriptor(duration, 1000) +
         R"(, "parameters": {"/kinematics/lambda": [)" + values + "]}}}";
}

// A grid over /duration run one after the other (-j 1): the short first run completes at once,
// the 600 s second one (~0.25 s in Release, ~10 s under ASan) is still running when the test
// signals, and the short rest keep the resume cheap.
std::string staggered_suite(const std::string& name) {
  return R"({"name": ")" + name + R"(", "grid": {"name": "g", "base": )" + descriptor(0.05, 1000) +
         R"(, "parameters": {"/duration": [0.05, 600, 0.06, 0.07]}}})";
}

pid_t dead_pid() {
  const pid_t p = ::fork();
  if (p == 0) ::_exit(0);
  ::waitpid(p, nullptr, 0);
  return p;
}

class DataSafety : public ::testing::Test {
 protected:
  DataSafety() : t_(std::string("safety_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()) {
    write_text(t_ / "e.json", descriptor(0.05, 10));
    write_text(t_ / "s.suite.json", grid_suite("s", 0.05, 2));
  }
  fs::path dir() const { return t_.path; }
  std::string run_args(const fs::path& out) const {
    return "run '" + (dir() / "e.json").string() + "' --out '" + out.string() + "' -q";
  }
  std::string suite_args(const fs::path& out, const char* suite = "s.suite.json") const {
    return "suite '" + (dir() / suite).string() + "' --out '" + out.string() + "' -q -j 1";
  }
  suite_test::TempDir t_;
};

}  // namespace

TEST_F(DataSafety, ForcedSuiteIntoTheCurrentDirectoryIsRefused) {
  fs::create_directories(dir() / "sb");
  write_text(dir() / "sb" / "precious", "x");
  auto r = sh(suite_args(".") + " --force", dir() / "sb");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("name the directory itself"), std::string::npos) << r.err;
  r = sh(suite_args("../sb") + " --force", dir() / "sb");  // the same place, named
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("current directory"), std::string::npos) << r.err;
  EXPECT_EQ(entries(dir() / "sb"), std::vector<std::string>{"precious"});
  EXPECT_EQ(read_text(dir() / "sb" / "precious"), "x");
}

TEST_F(DataSafety, SymbolicLinksAreRefusedAndTheirTargetsKept) {
  fs::create_directories(dir() / "target");
  write_text(dir() / "target" / "keep", "k");
  fs::create_directory_symlink(dir() / "target", dir() / "lnk");
  for (const std::string& args : {run_args(dir() / "lnk/") + " --force", run_args(dir() / "lnk"),
                                  suite_args(dir() / "lnk/") + " --force",
                                  suite_args(dir() / "lnk") + " --resume"}) {
    const auto r = sh(args, dir());
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("symbolic link"), std::string::npos) << r.err;
  }
  EXPECT_EQ(entries(dir() / "target"), std::vector<std::string>{"keep"});
}

TEST_F(DataSafety, TheRootDirectoryIsRefused) {
  const auto r = sh(run_args("/") + " --force", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("root directory"), std::string::npos) << r.err;
}

TEST_F(DataSafety, ForeignDirectoriesAndFilesAreRefused) {
  fs::create_directories(dir() / "checkout" / ".git");
  write_text(dir() / "checkout" / ".git" / "HEAD", "ref: refs/heads/main\n");
  write_text(dir() / "plain", "p");
  fs::create_directories(dir() / "empty");
  ASSERT_EQ(sh(suite_args(dir() / "suite"), dir()).code, 0);
  struct Case {
    fs::path out;
    const char* why;
  };
  for (const Case& c : {Case{dir() / "checkout", "no valid sgfpt marker"}, Case{dir() / "plain", "not a directory"},
                        Case{dir() / "empty", "no valid sgfpt marker"}, Case{dir() / "suite", "sgfpt suite directory"}}) {
    const auto r = sh(run_args(c.out) + " --force", dir());
    EXPECT_EQ(r.code, 2) << c.out << "\n" << r.err;
    EXPECT_NE(r.err.find(c.why), std::string::npos) << r.err;
  }
  EXPECT_EQ(read_text(dir() / "checkout" / ".git" / "HEAD"), "ref: refs/heads/main\n");
  EXPECT_EQ(read_text(dir() / "plain"), "p");
  EXPECT_TRUE(fs::is_empty(dir() / "empty"));
  EXPECT_TRUE(fs::exists(dir() / "suite" / "summary.csv"));
  // Without --force an existing path is refused whatever it is, and left as it was.
  const auto r = sh(run_args(dir() / "plain"), dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exists; pass --force"), std::string::npos) << r.err;
}

TEST_F(DataSafety, HomeCurrentDirectoryAncestorsAndInputDirectoriesAreRefusedEvenWhenMarked) {
  // Each is a genuine sgfpt run directory, so only the place itself is the reason.
  for (const char* d : {"home", "outer", "holder"}) ASSERT_EQ(sh(run_args(dir() / d), dir()).code, 0) << d;
  auto r = sh(run_args(dir() / "home") + " --force", dir(), "HOME='" + (dir() / "home").string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("home directory"), std::string::npos) << r.err;
  fs::create_directories(dir() / "outer" / "inner");
  r = sh("run ../../e.json --out ../../outer --force -q", dir() / "outer" / "inner");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("current directory or one of its ancestors"), std::string::npos) << r.err;
  r = sh("run ../../e.json --out ../inner/../../outer --force -q", dir() / "outer" / "inner");  // `..` resolved
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("current directory or one of its ancestors"), std::string::npos) << r.err;
  write_text(dir() / "holder" / "mine.json", descriptor(0.05, 10));
  r = sh("run '" + (dir() / "holder" / "mine.json").string() + "' --out '" + (dir() / "holder").string() + "' --force", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the input file"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "holder" / "mine.json"));
  EXPECT_TRUE(fs::exists(dir() / "outer" / "inner"));
}

TEST_F(DataSafety, ForcedRunReplacesItsOwnDirectoryWholeAndLeavesNothingBeside) {
  ASSERT_EQ(sh(run_args(dir() / "out"), dir()).code, 0);
  EXPECT_EQ(io::marker_kind(dir() / "out"), std::optional<std::string>("run"));
  write_text(dir() / "e.json", descriptor(0.08, 10));
  ASSERT_EQ(sh(run_args(dir() / "out") + " --force", dir()).code, 0);
  const auto summary = nlohmann::json::parse(read_text(dir() / "out" / "summary.json"));
  EXPECT_EQ(summary["control_steps"], 80);
  EXPECT_EQ(entries(dir()), (std::vector<std::string>{"e.json", "out", "s.suite.json"}));
}

TEST_F(DataSafety, TemporariesOfDeadProcessesAreCleanedOnlyWhenTheyAreOurs) {
  const pid_t gone = dead_pid();
  const fs::path ours = dir() / (".out.tmp-" + std::to_string(gone) + "-deadbeef");
  const fs::path foreign = dir() / (".out.tmp-" + std::to_string(gone) + "-cafebabe");
  fs::create_directories(ours);
  io::write_marker(ours, io::OutputKind::run);
  io::record_in_manifest(ours, "series.csv");  // as the killed run recorded it before writing
  write_text(ours / "series.csv", "partial");
  const fs::path empty_ours = dir() / (".out.tmp-" + std::to_string(gone) + "-0123abcd");  // killed before its marker
  fs::create_directories(empty_ours);
  fs::create_directories(foreign);
  write_text(foreign / "mine", "m");
  ASSERT_EQ(sh(run_args(dir() / "out"), dir()).code, 0);
  EXPECT_FALSE(fs::exists(ours));
  EXPECT_FALSE(fs::exists(empty_ours));
  EXPECT_EQ(read_text(foreign / "mine"), "m");  // unmarked and not empty: not sgfpt's
  // (A file of the user's inside a marked one: Ownership.AUsersFileInAKilledStagingDirectory…)
}

TEST_F(DataSafety, SignalsStopARunAndLeaveNoTemporaryDirectory) {
  write_text(dir() / "long.json", descriptor(20000.0, 1000));
  for (const int sig : {SIGINT, SIGTERM}) {
    signal_test::Child c = child("run long.json --out out -q", dir());
    ASSERT_TRUE(eventually([&] { return has_temporary(dir()); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ::kill(c.pid, sig);
    EXPECT_EQ(c.wait(), 128 + sig);
    EXPECT_NE(read_text(c.err).find(sig == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"),
              std::string::npos) << read_text(c.err);
    EXPECT_FALSE(has_temporary(dir()));
    EXPECT_FALSE(fs::exists(dir() / "out"));
  }
}

TEST_F(DataSafety, SigtermStopsAnAccuracyStudy) {
  const fs::path study = kSource / "experiments/studies/fully_soft_adaptive.accuracy.json";
  signal_test::Child c = child("accuracy '" + study.string() + "' --out acc", dir());
  ASSERT_TRUE(eventually([&] { return !read_text(c.err).empty(); }));  // its first progress line
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(c.wait(), 143);
  EXPECT_NE(read_text(c.err).find("interrupted by SIGTERM"), std::string::npos) << read_text(c.err);
  EXPECT_FALSE(fs::exists(dir() / "acc"));
  EXPECT_FALSE(has_temporary(dir()));
}

TEST_F(DataSafety, SigintStopsASuiteThatResumeCompletes) {
  write_text(dir() / "slow.suite.json", staggered_suite("slow"));
  signal_test::Child c = child(suite_args(dir() / "out", "slow.suite.json"), dir());
  ASSERT_TRUE(eventually([&] { return has_complete_run(dir() / "out"); }));
  ::kill(c.pid, SIGINT);
  EXPECT_EQ(c.wait(), 130);
  const std::string err = read_text(c.err);
  EXPECT_NE(err.find("--resume"), std::string::npos) << err;
  EXPECT_FALSE(has_temporary(dir() / "out"));
  EXPECT_FALSE(fs::exists(dir() / "out" / "summary.csv"));
  const auto r = sh(suite_args(dir() / "out", "slow.suite.json") + " --resume", dir());
  EXPECT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> runs = entries(dir() / "out");
  EXPECT_EQ(std::count_if(runs.begin(), runs.end(), [](const std::string& e) { return e.starts_with("g-"); }), 4);
}

TEST_F(DataSafety, ForcedSuiteKilledMidwayKeepsTheOldSuiteWhole) {
  ASSERT_EQ(sh(suite_args(dir() / "out"), dir()).code, 0);
  const std::string before = read_text(dir() / "out" / "summary.csv");
  write_text(dir() / "slow.suite.json", staggered_suite("slow"));
  {
    signal_test::Child c = child(suite_args(dir() / "out", "slow.suite.json") + " --force", dir());
    // The new suite is built beside the old one: wait for its first complete run there.
    ASSERT_TRUE(eventually([&] {
      for (const std::string& e : entries(dir()))
        if (io::is_temporary_name(e) && has_complete_run(dir() / e)) return true;
      return false;
    }));
    ::kill(c.pid, SIGKILL);
    c.wait();
  }
  EXPECT_EQ(read_text(dir() / "out" / "summary.csv"), before);
  EXPECT_TRUE(has_temporary(dir()));  // the killed process's staging, for the next run to clean
  ASSERT_EQ(sh(suite_args(dir() / "out") + " --force", dir()).code, 0);
  EXPECT_FALSE(has_temporary(dir()));
  EXPECT_EQ(suite_test::without_wall_times(read_text(dir() / "out" / "summary.csv")),
            suite_test::without_wall_times(before));
}

TEST_F(DataSafety, ASecondProcessOnALockedSuiteIsRefused) {
  write_text(dir() / "slow.suite.json", grid_suite("slow", 3000.0, 3));
  signal_test::Child c = child(suite_args(dir() / "out", "slow.suite.json"), dir());
  ASSERT_TRUE(eventually([&] { return fs::exists(dir() / "out") && has_temporary(dir() / "out"); }));
  for (const char* flag : {" --resume", " --force"}) {
    const auto r = sh(suite_args(dir() / "out", "slow.suite.json") + flag, dir());
    EXPECT_EQ(r.code, 2) << flag << "\n" << r.err;
    EXPECT_NE(r.err.find("in use by another sgfpt process"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(has_temporary(dir() / "out"));  // the first process's run in progress is untouched
  ::kill(c.pid, SIGINT);
  EXPECT_EQ(c.wait(), 130);
}

TEST_F(DataSafety, ResumeRefusesAChangedFuzzyFileAndKeepsCopiesOfTheInputs) {
  fs::create_directories(dir() / "sub");
  fs::copy_file(kSource / "experiments/fuzzy/mu_s.fll", dir() / "sub" / "mu_s.fll");
  nlohmann::json base = nlohmann::json::parse(descriptor(0.05, 10));
  base["controller"]["model"]["fuzzy"] = {{"sin", {{"file", "mu_s.fll"}}}};
  write_text(dir() / "sub" / "base.json", base.dump());
  // The grid value's path is relative to the suite file, wherever sgfpt is started from.
  write_text(dir() / "sub" / "f.suite.json", R"({"name": "f", "grid": {"base": "base.json",
      "parameters": {"/controller/model/fuzzy/cos": [{"file": "mu_s.fll"}], "/kinematics/lambda": [3, 4]}}})");
  fs::create_directories(dir() / "elsewhere");
  const std::string args = "suite ../sub/f.suite.json --out ../out -q";
  auto r = sh(args, dir() / "elsewhere");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"f.suite.json", "base.json", "mu_s.fll"})
    EXPECT_EQ(read_text(dir() / "out" / "inputs" / f), read_text(dir() / "sub" / f)) << f;
  // The copies are a suite of their own, with the same results (experiment.json and
  // summary.csv differ: they name the copied fuzzy file).
  r = sh("suite '" + (dir() / "out" / "inputs" / "f.suite.json").string() + "' --out copy -q", dir());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_text(dir() / "copy" / "g-0001" / "series.csv"), read_text(dir() / "out" / "g-0001" / "series.csv"));

  write_text(dir() / "sub" / "mu_s.fll", read_text(dir() / "sub" / "mu_s.fll") + "\n# edited\n");
  r = sh(args + " --resume", dir() / "elsewhere");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("mu_s.fll changed since the suite began"), std::string::npos) << r.err;
  r = sh(args + " --force", dir() / "elsewhere");
  EXPECT_EQ(r.code, 0) << r.err;
  r = sh(args + " --resume", dir() / "elsewhere");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(DataSafety, SuiteAndBlockNamesAreCheckedAtLoad) {
  const std::string base = descriptor(0.05, 10);
  struct Case {
    std::string suite, pointer;
  };
  for (const Case& c : {Case{R"({"name": "s", "grid": {"name": ")" + std::string(300, 'b') +
                                 R"(", "base": )" + base + R"(, "parameters": {"/plant/m": [1]}}})", "/grid/name"},
                        Case{R"({"name": "s", "grid": {"name": ".hidden", "base": )" + base +
                                 R"(, "parameters": {"/plant/m": [1]}}})", "/grid/name"},
                        Case{R"({"name": "a/b", "experiments": [)" + base + "]}", "/name"},
                        Case{R"({"name": ")" + std::string(65, 's') + R"(", "experiments": [)" + base + "]}", "/name"}}) {
    write_text(dir() / "n.suite.json", c.suite);
    const auto r = sh(suite_args(dir() / "out", "n.suite.json"), dir());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("error: " + c.pointer + ": "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "out"));
  }
  // A free descriptor name of 300 characters still runs: its run id is cut to 128.
  nlohmann::json d = nlohmann::json::parse(base);
  d["name"] = std::string(300, 'n');
  write_text(dir() / "n.suite.json", nlohmann::json{{"name", "s"}, {"experiments", {d}}}.dump());
  const auto r = sh(suite_args(dir() / "out", "n.suite.json"), dir());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "out" / std::string(128, 'n') / "summary.json"));
}

TEST_F(DataSafety, SizesAreCheckedAndTheOutputDirectoryFirst) {
  std::string values;
  for (int i = 0; i < 1001; ++i) values += (i ? ", " : "") + std::to_string(1 + i * 1e-3);
  write_text(dir() / "huge.suite.json", R"({"name": "h", "grid": {"base": )" + descriptor(0.05, 10) +
      R"(, "parameters": {"/plant/m": [)" + values + R"(], "/plant/L": [)" + values + "]}}}");
  fs::create_directories(dir() / "taken");
  auto r = sh(suite_args(dir() / "taken", "huge.suite.json"), dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;  // said before 1e6 runs are expanded
  r = sh(suite_args(dir() / "out", "huge.suite.json"), dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("more than 1000000 runs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "out"));
  write_text(dir() / "six.suite.json", grid_suite("six", 0.02, 6));
  r = sh(suite_args(dir() / "out", "six.suite.json") + " --max-runs 5", dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("more than 5 runs"), std::string::npos) << r.err;
  r = sh(suite_args(dir() / "out", "six.suite.json") + " --max-runs 6", dir());
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(DataSafety, ThreadsAreCappedAtTheNumberOfRuns) {
  const auto r = sh("suite s.suite.json --out out -j 20000", dir());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("2 runs on 2 threads"), std::string::npos) << r.err;
}

TEST_F(DataSafety, PlotAndFuzzyExportWriteOnlyIntoDirectoriesTheyMade) {
  write_text(dir() / "sigmoid.json", R"({"kind": "atanh_tanh", "D": 0.3})");
  fs::create_directories(dir() / "mine");
  write_text(dir() / "mine" / "fixed_point.gp", "my own script");
  const fs::path paper = kSource / "experiments/paper/soft_adaptive.json";
  auto r = sh("plot --fixed-point sigmoid.json --out mine -q", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  r = sh("fuzzy export '" + paper.string() + "' --format fll --out mine", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  r = sh("fuzzy export '" + paper.string() + "' --format fll --function sin --out mine/fixed_point.gp", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(entries(dir() / "mine"), std::vector<std::string>{"fixed_point.gp"});
  EXPECT_EQ(read_text(dir() / "mine" / "fixed_point.gp"), "my own script");
  // New directories are made and marked; a second export into its own directory is fine.
  for (int i = 0; i < 2; ++i) {
    r = sh("fuzzy export '" + paper.string() + "' --format fll --out fll", dir());
    EXPECT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(io::marker_kind(dir() / "fll"), std::optional<std::string>("fuzzy_export"));
  // A bad sigmoid creates nothing.
  write_text(dir() / "bad.json", R"({"kind": "atanh_tanh", "D": "x"})");
  r = sh("plot --fixed-point bad.json --out fresh -q", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "fresh"));
}

// The findings of an adversarial review, one test each.

TEST_F(DataSafety, AMissingDirectoryFollowedByDotDotIsResolvedBeforeTheChecks) {
  ASSERT_EQ(sh(run_args(dir() / "r2"), dir()).code, 0);
  write_text(dir() / "r2" / "my.json", descriptor(0.05, 10));
  auto r = sh("run r2/my.json --out nd/../r2 --force -q", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the input file"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "r2" / "my.json"));
  EXPECT_FALSE(fs::exists(dir() / "nd"));
  // The current directory, reached through a missing directory and `..`.
  r = sh("run ../e.json --out nd/../../r2 --force -q", dir() / "r2");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("current directory"), std::string::npos) << r.err;
  // The home directory, the same way.
  r = sh(run_args(dir() / "nope" / ".." / "r2") + " --force", dir(), "HOME='" + (dir() / "r2").string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("home directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "r2" / "my.json"));
  EXPECT_FALSE(fs::exists(dir() / "nope"));
}

TEST_F(DataSafety, ALastComponentDotOrDotDotIsRefusedBeforeAnyWork) {
  ASSERT_EQ(sh(run_args(dir() / "r1"), dir()).code, 0);
  fs::create_directory_symlink(dir() / "r1", dir() / "lnk");
  for (const char* out : {"r1/.", "lnk/.", "newdir/..", "r1/.."}) {
    const auto r = sh(run_args(dir() / out) + " --force", dir());
    EXPECT_EQ(r.code, 2) << out << "\n" << r.err;
    EXPECT_NE(r.err.find("name the directory itself"), std::string::npos) << r.err;
  }
  for (const std::string& args : {std::string("plot --fixed-point sigmoid.json --out nd/.. -q"),
                                 "fuzzy export '" + (kSource / "experiments/paper/soft_adaptive.json").string() +
                                     "' --format fll --out nd2/.."}) {
    write_text(dir() / "sigmoid.json", R"({"kind": "atanh_tanh", "D": 0.3})");
    const auto r = sh(args, dir());
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir() / "newdir"));
  EXPECT_FALSE(fs::exists(dir() / "nd"));
  EXPECT_FALSE(fs::exists(dir() / "nd2"));
  EXPECT_FALSE(fs::exists(dir() / "fixed_point.gp"));
  EXPECT_FALSE(has_temporary(dir() / "r1"));
}

TEST_F(DataSafety, PlotWritesOnlyIntoDirectoriesSgfptWrote) {
  ASSERT_EQ(sh(run_args(dir() / "r1"), dir()).code, 0);
  fs::create_directories(dir() / "foreign");
  for (const char* f : {"series.csv", "summary.json", "experiment.json"})
    fs::copy_file(dir() / "r1" / f, dir() / "foreign" / f);
  write_text(dir() / "foreign" / "tracking.png", "precious");
  auto r = sh("plot foreign -q", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no valid sgfpt marker"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir() / "foreign" / "tracking.png"), "precious");
  // --paper: a directory with figure names but no marker is refused.
  fs::create_directories(dir() / "paper");
  write_text(dir() / "paper" / "summary.md", "my notes");
  r = sh("plot --paper paper -q", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(read_text(dir() / "paper" / "summary.md"), "my notes");
}

TEST_F(DataSafety, SuiteInputsAreRecordedWhereTheKernelReadsThem) {
  ASSERT_EQ(sh(suite_args(dir() / "OLD"), dir()).code, 0);
  // The input is a file of the old suite's own (so only where it is can refuse the suite), named
  // through a link into OLD: lexically it is beside the decoy, for the kernel it is in OLD.
  fs::create_directories(dir() / "lx" / "g-0000");
  write_text(dir() / "lx" / "g-0000" / "experiment.json", descriptor(0.05, 10));  // the decoy
  fs::create_directory_symlink(dir() / "OLD" / "inputs", dir() / "lx" / "lnk");
  write_text(dir() / "lx" / "x.suite.json", R"({"name": "x", "experiments": ["lnk/../g-0000/experiment.json"]})");
  const auto r = sh("suite lx/x.suite.json --out OLD --force -q", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the input file"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "OLD" / "g-0000" / "experiment.json"));
}

TEST_F(DataSafety, ReplacingNeverEntersAMountPoint) {
  ASSERT_EQ(sh(run_args(dir() / "r6"), dir()).code, 0);
  // Even a directory the manifest records is another file system's once something is mounted on it.
  io::create_owned_directories(dir() / "r6" / "mnt");
  fs::create_directories(dir() / "precious");
  write_text(dir() / "precious" / "data.txt", "x");
  if (::mount((dir() / "precious").c_str(), (dir() / "r6" / "mnt").c_str(), nullptr, MS_BIND, nullptr) != 0)
    GTEST_SKIP() << "cannot bind-mount (needs root): " << std::strerror(errno);
  auto r = sh(run_args(dir() / "r6") + " --force", dir());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("r6/mnt"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir() / "precious" / "data.txt"), "x");
  // Removing the old tree after a swap never enters it either (a mount made after the check):
  // what is left is kept, visibly.
  ::umount2((dir() / "r6" / "mnt").c_str(), MNT_DETACH);
  {
    io::StagedDirectory staged(dir() / "r6", io::OutputKind::run, /*replace=*/true);
    ASSERT_EQ(::mount((dir() / "precious").c_str(), (dir() / "r6" / "mnt").c_str(), nullptr, MS_BIND, nullptr), 0);
    EXPECT_THROW(staged.commit(), sgfpt::io::IoError);
  }
  EXPECT_EQ(read_text(dir() / "precious" / "data.txt"), "x");
  for (const std::string& e : entries(dir()))
    if (e.starts_with("r6.kept-") && fs::exists(dir() / e / "mnt")) ::umount2((dir() / e / "mnt").c_str(), MNT_DETACH);
  ::umount2((dir() / "r6" / "mnt").c_str(), MNT_DETACH);
  EXPECT_EQ(read_text(dir() / "precious" / "data.txt"), "x");
}

TEST_F(DataSafety, TwoSigtermsAtOnceStillStopCleanly) {
  write_text(dir() / "slow.suite.json", grid_suite("slow", 1500.0, 4));
  signal_test::Child c = child("suite slow.suite.json --out out -q -j 2", dir());
  ASSERT_TRUE(eventually([&] { return fs::exists(dir() / "out") && has_temporary(dir() / "out"); }));
  ::kill(c.pid, SIGTERM);  // as `timeout` does: the process, then its group
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(c.wait(), 143);
  EXPECT_NE(read_text(c.err).find("interrupted by SIGTERM"), std::string::npos) << read_text(c.err);
  EXPECT_FALSE(has_temporary(dir() / "out"));
}

TEST_F(DataSafety, RunIdsThatAreTheSuitesOwnFileNamesAreRefused) {
  for (const char* name : {"summary.csv", "suite.json", "inputs", "metrics.png"}) {
    nlohmann::json d = nlohmann::json::parse(descriptor(0.05, 10));
    d["name"] = name;
    write_text(dir() / "t.suite.json", nlohmann::json{{"name", "t"}, {"experiments", {d}}}.dump());
    const auto r = sh(suite_args(dir() / "SJ", "t.suite.json"), dir());
    EXPECT_EQ(r.code, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find("error: /experiments/0: "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "SJ"));
  }
}

TEST_F(DataSafety, StaleCleanupLeavesForeignFilesThatLookLikeTemporaries) {
  const fs::path file = dir() / (".out.tmp-" + std::to_string(dead_pid()) + "-abc");
  write_text(file, "mine");
  ASSERT_EQ(sh(run_args(dir() / "out"), dir()).code, 0);
  EXPECT_EQ(read_text(file), "mine");
}

TEST(TemporaryNames, OnlySgfptsOwnPatternIsRecognised) {
  EXPECT_TRUE(io::is_temporary_name(".out.tmp-123-0a1b2c3d"));
  EXPECT_TRUE(io::is_temporary_name(".summary.csv.tmp-9-000000ff"));
  EXPECT_TRUE(io::is_temporary_name(".run.old-77-00000000"));
  EXPECT_EQ(io::temporary_name_pid(".out.tmp-123-0a1b2c3d"), 123);
  for (const char* name : {"out.tmp-123-0a", ".out.tmp-", ".out.tmp-12", ".out.tmp-x-0a", ".out.tmp-1-XYZ",
                           ".git", ".bashrc.tmp-old", ".tmp-1-a",
                           ".summary.csv.tmp-9-ff"})  // sgfpt writes eight hex digits, always
    EXPECT_FALSE(io::is_temporary_name(name)) << name;
}
