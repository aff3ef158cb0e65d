// `sgfpt suite --resume` after a real SIGKILL mid-suite: only missing runs are run, and DIR ends
// as an uninterrupted run's (wall times aside).
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include <sgfpt/io/manifest.hpp>
#include "suite_test_util.hpp"

extern char** environ;
using suite_test::TempDir;
namespace fs = std::filesystem;

namespace {

long complete_runs(const fs::path& dir) {
  long n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (fs::exists(e.path() / "summary.json")) ++n;
  return n;
}

}  // namespace

TEST(SuiteResume, AfterSigkillResumeGivesTheUninterruptedDirectory) {
  TempDir t("suite_resume");
  constexpr long kRuns = 100;  // ~12 ms each on one thread
  suite_test::write_text(t / "r.suite.json", R"({"name": "r", "monte_carlo": {"base": )" +
      suite_test::quick_base(10.0, 100) + R"(, "samples": 100, "seed": 5,
      "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}, "/kinematics/lambda": {"uniform": [2, 6]}}}})");
  const std::string suite = (t / "r.suite.json").string(), out = (t / "killed").string();

  std::vector<std::string> args = {SGFPT_EXE, "suite", suite, "--out", out, "-j", "1", "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, SGFPT_EXE, nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (complete_runs(out) < 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the suite finished before it was killed";
  const long before = complete_runs(out);
  EXPECT_GE(before, 10);
  EXPECT_LT(before, kRuns);
  EXPECT_FALSE(fs::exists(t / "killed/summary.csv"));
  // Runs are recorded in the suite's manifest before their staging directories appear.
  sgfpt::io::record_in_manifest(t / "killed", "mc-0099/");
  sgfpt::io::record_in_manifest(t / "killed", "mc-0098/");
  const pid_t gone = ::fork();  // the killed process's pid: one that has ended
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string killed = std::to_string(gone);
  fs::create_directory(t / ("killed/.mc-0099.tmp-" + killed + "-deadbeef"));  // a half-written run
  // … and one killed while it wrote its marker: only the marker's temporary file inside.
  fs::create_directory(t / ("killed/.mc-0098.tmp-" + killed + "-deadbeef"));
  suite_test::write_text(t / ("killed/.mc-0098.tmp-" + killed + "-deadbeef/..sgfpt-output.json.tmp-" + killed + "-cafe0000"), "{");

  const auto plain = suite_test::sgfpt("suite " + suite + " --out " + out, t.path);
  EXPECT_EQ(plain.code, 2);  // DIR exists: needs --resume
  const auto resumed = suite_test::sgfpt("suite " + suite + " --out " + out + " --resume -j 2", t.path);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  // Only the missing runs ran: one progress line each, besides the estimate's and the last.
  EXPECT_EQ(std::count(resumed.err.begin(), resumed.err.end(), '\n'), kRuns - before + 2) << resumed.err;
  const auto full = suite_test::sgfpt("suite " + suite + " --out " + (t / "full").string() + " -j 2 -q", t.path);
  ASSERT_EQ(full.code, 0) << full.err;
  EXPECT_EQ(suite_test::compare_dirs(t / "killed", t / "full"), "");
  for (const auto& e : fs::directory_iterator(t / "killed"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();

  // Another suite in the same DIR is refused.
  suite_test::write_text(t / "other.suite.json", R"({"name": "other", "grid": {"base": )" +
      suite_test::quick_base(1.0, 100) + R"(, "parameters": {"/plant/m": [0.5]}}})");
  const auto other = suite_test::sgfpt("suite " + (t / "other.suite.json").string() + " --out " + out + " --resume", t.path);
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("another suite"), std::string::npos) << other.err;
}
