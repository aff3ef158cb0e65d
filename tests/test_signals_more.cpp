// Stopping, continued (issue 33): the statistics of a suite's stats.csv and of `sgfpt compare`
// (bootstrap intervals, seconds to minutes for big suites) stop on SIGINT within about a
// second; a closed stdout/stderr pipe (`| head -1`) does not kill the work; a signal stops what
// gnuplot started too, not gnuplot alone. End to end, each with a child process and a real
// signal or pipe.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/output_dir.hpp>
#include "signal_test_util.hpp"
#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using signal_test::Child;
using suite_test::read_text;
using suite_test::write_text;

// From the signal to the exit: the aim is about a second; the bound leaves room for a loaded
// machine, far below what these steps took without polling (a bootstrap of 3·10⁵ values, 9 s).
constexpr double kStopWithin = 4.0;
constexpr double kDeadline = 60.0;  // for the child to end at all

std::string exe() { return std::string("'") + SGFPT_EXE + "'"; }

// A run of 10 control cycles, every metric sampled, no series file: quick to run by thousands.
json tiny_run() {
  return json::parse(R"({"name": "tiny", "duration": 0.01,
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "controller": {"model": {"kind": "fully_soft"},
                   "adaptation": {"kind": "sgfpt", "A": -8.0, "tuner": {"kind": "forgetting_buffer"}}},
    "integrator": {"kind": "euler", "step": 1e-3}, "output": {"format": "none"}})");
}

// A grid of n tiny runs.
std::string grid_of(int n) {
  json lambda = json::array();
  for (int i = 0; i < n; ++i) lambda.push_back(2.0 + 0.001 * i);
  return json{{"name", "many"}, {"grid", {{"name", "g"}, {"base", tiny_run()}, {"parameters", {{"/kinematics/lambda", lambda}}}}}}
      .dump();
}

bool has_temporary(const fs::path& d) {
  for (const auto& e : fs::directory_iterator(d))
    if (sgfpt::io::is_temporary_name(e.path().filename().string())) return true;
  return false;
}

// Seconds from now until the child ends (-1 if it has not within kDeadline), and its exit code.
std::pair<double, int> time_to_exit(Child& c) {
  const auto start = std::chrono::steady_clock::now();
  const int code = c.wait_for(kDeadline);
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), code};
}

class SignalsMore : public ::testing::Test {
 protected:
  SignalsMore() : t_(std::string("signals_more_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()) {}
  fs::path dir() const { return t_.path; }
  fs::path script(const std::string& name, const std::string& text) const {
    const fs::path p = dir() / name;
    write_text(p, text);
    fs::permissions(p, fs::perms::owner_all);
    return p;
  }
  suite_test::TempDir t_;
};

}  // namespace

TEST_F(SignalsMore, AResumeStopsWhileStatsCsvIsComputed) {
  // 2500 complete runs: --resume re-assembles summary.csv (the same bytes) and stats.csv, whose
  // 14 bootstrap intervals of 2500 values took 1.7 s that SIGINT did not interrupt.
  write_text(dir() / "s.suite.json", grid_of(2500));
  ASSERT_EQ(suite_test::sgfpt("suite '" + (dir() / "s.suite.json").string() + "' --out '" + (dir() / "out").string() + "' -q", dir()).code, 0);
  const fs::path out = dir() / "out";
  const std::string summary = read_text(out / "summary.csv"), stats = read_text(out / "stats.csv");
  struct stat before{};
  ASSERT_EQ(::stat((out / "summary.csv").c_str(), &before), 0);
  // The statistics come once summary.csv's new text is complete: in its temporary file (or,
  // where they came after it, once it has replaced summary.csv).
  const auto summary_done = [&] {
    struct stat now{};
    if (::stat((out / "summary.csv").c_str(), &now) == 0 && now.st_ino != before.st_ino) return true;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec)) {
      const std::string name = e.path().filename().string();
      if (name.starts_with(".summary.csv.tmp") && fs::file_size(e.path(), ec) == summary.size()) return true;
    }
    return false;
  };
  Child c(exe() + " suite s.suite.json --out out -q --resume", dir());
  ASSERT_TRUE(signal_test::eventually(summary_done));
  ::kill(c.pid, SIGINT);
  const auto [seconds, code] = time_to_exit(c);
  EXPECT_EQ(code, 130) << read_text(c.err);
  EXPECT_LT(seconds, kStopWithin);
  EXPECT_NE(read_text(c.err).find("interrupted by SIGINT: suite many stopped with 2500 of 2500 runs complete"),
            std::string::npos)
      << read_text(c.err);
  EXPECT_EQ(read_text(out / "summary.csv"), summary);  // both as they were
  EXPECT_EQ(read_text(out / "stats.csv"), stats);
  EXPECT_FALSE(has_temporary(out));
}

TEST_F(SignalsMore, CompareStopsWhileItsBootstrapRuns) {
  // A suite directory whose summary.csv pairs 3·10⁵ samples of two blocks on two metrics: each
  // ratio's bootstrap interval was 9 s (6·10⁸ draws) that SIGINT did not interrupt.
  const std::string spec = R"("base": )" + tiny_run().dump() + R"(, "samples": 1, "parameters": {"/kinematics/lambda": {"uniform": [1, 4]}})";
  write_text(dir() / "s.suite.json", R"({"name": "pairs", "monte_carlo": [{"name": "a", )" + spec + R"(}, {"name": "b", )" + spec + "}]}");
  ASSERT_EQ(suite_test::sgfpt("suite '" + (dir() / "s.suite.json").string() + "' --out '" + (dir() / "big").string() + "' -q", dir()).code, 0);
  constexpr long kPairs = 300000;
  {
    std::ofstream csv(dir() / "big" / "summary.csv", std::ios::binary | std::ios::trunc);
    csv << "run,block,sample,status,max_abs_error_1,max_abs_error_2\n";
    std::uint64_t x = 12345;
    const auto next = [&x] {  // a value in [0.01, 1.01): a 64-bit LCG's top bits
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;
      return 0.01 + static_cast<double>(x >> 11) * 0x1.0p-53;
    };
    for (const char* block : {"a", "b"})
      for (long i = 0; i < kPairs; ++i) csv << block << "-" << i << "," << block << "," << i << ",ok," << next() << "," << next() << "\n";
  }
  const fs::path gnuplot = script("stuck-gnuplot", "#!/bin/sh\nexec sleep 600\n");  // never reached
  Child c(exe() + " compare big --baseline a --gnuplot '" + gnuplot.string() + "'", dir());
  // Reading and pairing 6·10⁵ rows is about a second of CPU; the two bootstraps take seconds more.
  ASSERT_TRUE(signal_test::busy_for(c, 1.5 * signal_test::kSanitizerStretch));
  ::kill(c.pid, SIGINT);
  const auto [seconds, code] = time_to_exit(c);
  EXPECT_EQ(code, 130) << read_text(c.err);
  EXPECT_LT(seconds, kStopWithin);
  EXPECT_NE(read_text(c.err).find("interrupted by SIGINT: while the figures' data were made"), std::string::npos)
      << read_text(c.err);
  EXPECT_FALSE(fs::exists(dir() / "big" / "compare.csv"));
  EXPECT_FALSE(has_temporary(dir() / "big"));
}

namespace {

// COMMAND with stdout and stderr into a pipe whose reader takes `lines` lines and closes it, as
// `COMMAND 2>&1 | head -1` does (0: `| true`); its exit code (128 + the signal that killed it).
int into_pipe_read_for(int lines, const std::string& command, const fs::path& cwd) {
  int p[2];
  if (::pipe(p) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, p[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, p[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, p[0]);
  posix_spawn_file_actions_addclose(&actions, p[1]);
  const std::string cmd = "cd '" + cwd.string() + "' && exec " + command;
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, "/bin/sh", &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(p[1]);
  if (rc != 0) {
    ::close(p[0]);
    return -1;
  }
  for (char ch = 0; lines > 0 && ::read(p[0], &ch, 1) == 1;) lines -= ch == '\n' ? 1 : 0;
  ::close(p[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_F(SignalsMore, AClosedPipeDoesNotStopASuite) {
  // One progress line per run on a pipe: the reader is gone after the first; SIGPIPE killed the
  // suite there (exit 141, the suite incomplete).
  write_text(dir() / "s.suite.json", grid_of(40));
  EXPECT_EQ(into_pipe_read_for(1, exe() + " suite s.suite.json --out out -j 1", dir()), 0);
  const std::string summary = read_text(dir() / "out" / "summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 41) << summary;
  EXPECT_TRUE(fs::exists(dir() / "out" / "stats.csv"));
  EXPECT_FALSE(has_temporary(dir() / "out"));
  // A pipe closed from the start: --resume, a run (its result on stdout once it is written), an
  // error (its exit code, not SIGPIPE's).
  EXPECT_EQ(into_pipe_read_for(0, exe() + " suite s.suite.json --out out --resume", dir()), 0);
  EXPECT_EQ(read_text(dir() / "out" / "summary.csv"), summary);
  write_text(dir() / "e.json", tiny_run().dump());
  EXPECT_EQ(into_pipe_read_for(0, exe() + " run e.json --out r", dir()), 0);
  EXPECT_TRUE(fs::exists(dir() / "r" / "summary.json"));
  EXPECT_EQ(into_pipe_read_for(0, exe() + " run missing.json --out r2", dir()), 2);
}

TEST_F(SignalsMore, AStopEndsWhatGnuplotStarted) {
  // A gnuplot that starts a program of its own and waits for it: SIGTERM to gnuplot alone left
  // that program running.
  json e = tiny_run();
  e["output"]["format"] = "csv";  // a series to draw
  write_text(dir() / "e.json", e.dump());
  ASSERT_EQ(suite_test::sgfpt("run '" + (dir() / "e.json").string() + "' --out '" + (dir() / "r").string() + "' -q", dir()).code, 0);
  const fs::path gnuplot = script("gnuplot-with-a-child", "#!/bin/sh\nsleep 600\nexit 0\n");
  for (const int sig : {SIGINT, SIGTERM}) {
    Child c(exe() + " plot r --gnuplot '" + gnuplot.string() + "'", dir());
    std::vector<pid_t> started;  // gnuplot's children
    ASSERT_TRUE(signal_test::eventually([&] {  // (a run's first figure)
      for (const pid_t g : signal_test::children_of(c.pid))
        if (!(started = signal_test::children_of(g)).empty()) return true;
      return false;
    }, 20));
    ::kill(c.pid, sig);  // to sgfpt alone, as `kill PID` does
    EXPECT_EQ(c.wait_for(kDeadline), 128 + sig);
    for (const pid_t p : started)  // ended (a zombie until whoever inherited it reaps it)
      EXPECT_TRUE(signal_test::eventually([p] {
        const std::vector<std::string> f = signal_test::stat_fields(p);
        return f.empty() || f[0] == "Z";
      }, 5))
          << "gnuplot's child " << p << " left running";
  }
}
