// Bounded outputs (issue 33, item 5): the estimate of a run's files is an upper bound within a
// small factor of what it writes, its strings counted (a long description, a long name, a grid
// over /description); `run`, `suite` and `validate` refuse a run estimated above --max-output
// (default 1 GiB) with exit 2 before anything is written; and a write that fails stops the run
// at once (RLIMIT_FSIZE: a file that may not grow, no root needed), exit 1, nothing left under
// the final name.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "descriptor_cases.hpp"
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/suite/suite.hpp>
#include <sgfpt/suite/suite_runner.hpp>

namespace {

namespace fs = std::filesystem;
namespace io = sgfpt::io;
namespace suite = sgfpt::suite;
using cli_test::quoted;
using cli_test::Result;
using nlohmann::json;
using sgfpt::ExperimentConfig;
using sgfpt::OutputFormat;

const fs::path kSource = SGFPT_SOURCE_DIR;

json paper(const std::string& name) {
  return json::parse(cli_test::slurp(kSource / "experiments/paper" / (name + ".json")));
}

// The bytes of every file below `dir`.
double bytes_below(const fs::path& dir) {
  double total = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) total += static_cast<double>(e.file_size());
  return total;
}

// The entries of `dir`, sorted.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class OutputLimit : public cli_test::ScratchTest {
 protected:
  fs::path descriptor(const std::string& name, const json& j) const { return write(name, j.dump()); }
  // `sgfpt ARGS` with RLIMIT_FSIZE `bytes` and SIGXFSZ ignored, so that a write past it fails
  // with EFBIG (as a full disk fails with ENOSPC), under `timeout`.
  Result limited(const std::string& args, rlim_t bytes) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "timeout 120 " + quoted(SGFPT_EXE) + " " + args + " > " + quoted(out) + " 2> " +
                                quoted(err) + " < /dev/null";
    const pid_t pid = ::fork();
    if (pid == 0) {
      const rlimit r{bytes, bytes};
      ::setrlimit(RLIMIT_FSIZE, &r);
      std::signal(SIGXFSZ, SIG_IGN);  // kept across exec
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    Result r;
    if (WIFEXITED(status)) r.status = WEXITSTATUS(status);
    r.out = cli_test::slurp(out);
    r.err = cli_test::slurp(err);
    return r;
  }
};

// --- the estimate --------------------------------------------------------------------------

// Each run's files against io::estimate_output: never more, and at most twice as much (the
// numbers of series.csv are 15-19 bytes on these runs, the bound 25; summary.json has room for
// the longest message).
TEST_F(OutputLimit, TheEstimateBoundsWhatARunWritesWithinAFactorOfTwo) {
  std::vector<std::pair<std::string, json>> cases;
  for (const char* name : {"affine_adaptive", "fully_soft_nonadaptive"}) cases.emplace_back(name, paper(name));
  json npy = paper("soft_adaptive");
  npy["output"] = {{"format", "npy"}};
  cases.emplace_back("npy", npy);
  json none = paper("soft_adaptive");
  none["output"] = {{"format", "none"}};
  cases.emplace_back("none", none);
  json every = paper("affine_adaptive");
  every["output"] = {{"every", 7}};
  cases.emplace_back("every 7", every);
  cases.emplace_back("two-link arm, slotine_li",
                     json::parse(cli_test::slurp(kSource / "experiments/baselines/two_link_arm_slotine_li.json")));
  // The strings: a 2 MB description goes into experiment.json; a long name with control
  // characters (six bytes each in JSON) into experiment.json and summary.json.
  json described = paper("affine_adaptive");
  described["duration"] = 0.5;
  described["description"] = std::string(2'000'000, 'd');
  cases.emplace_back("long description", described);
  json named = paper("affine_adaptive");
  named["duration"] = 0.1;
  named["output"] = {{"format", "none"}};
  named["name"] = std::string(100'000, '\x01');
  cases.emplace_back("long name", named);
  for (const auto& [what, j] : cases) {
    SCOPED_TRACE(what);
    const ExperimentConfig c = io::parse_descriptor(j, kSource / "experiments/baselines");
    const io::OutputEstimate e = io::estimate_output(c, io::estimate_work(c));
    const fs::path out = dir_ / "run";
    io::run_experiment(c, out, false);
    const double actual = bytes_below(out);
    EXPECT_GE(e.total(), actual);
    EXPECT_LE(e.total(), 2 * actual);
    EXPECT_EQ(e.experiment, static_cast<double>(fs::file_size(out / "experiment.json")));  // exact
    if (c.output_format == OutputFormat::csv) {
      EXPECT_GE(e.series, static_cast<double>(fs::file_size(out / "series.csv")));
      EXPECT_LE(e.series, 2 * static_cast<double>(fs::file_size(out / "series.csv")));
    }
    fs::remove_all(out);
  }
}

// A grid over /description of 1 MB strings: each string is in its run's experiment.json, in
// summary.csv (quoted), in suite.json and in inputs/. The estimate `validate` prints covers the
// suite directory `suite` writes, within a factor of two.
TEST_F(OutputLimit, ASuitesEstimateCountsTheStringsOfEveryFile) {
  json base = paper("affine_adaptive");
  base["duration"] = 0.2;
  json values = json::array();
  for (int i = 0; i < 6; ++i) values.push_back(std::string(100'000, static_cast<char>('a' + i)) + "\"quoted\", and more");
  const fs::path file = descriptor(
      "s.suite.json", {{"name", "s"}, {"grid", {{"name", "g"}, {"base", base}, {"parameters", {{"/description", values}}}}}});
  suite::SuiteOutputEstimate e;
  const suite::Suite s = suite::load_checked(
      [&](const suite::ConfigVisitor& v) { return suite::Suite::load(file, suite::kDefaultMaxRuns, v); },
      io::kDefaultMaxOutput, "--max-output", &e);
  EXPECT_EQ(e.runs, 6);
  const Result v = sgfpt("validate " + quoted(file));
  ASSERT_EQ(v.status, 0) << v.err;
  // The CLI's summary.json records its command line (the in-process one does not): the same
  // message but for the last digits of the run directories' sizes.
  const std::string message = suite::output_message(s, e);
  EXPECT_NE(v.err.find("estimated output: 1206 series rows in all, " + message.substr(0, message.find(" (the largest"))),
            std::string::npos)
      << v.err << "\nexpected: " << message;
  const Result r = sgfpt("suite " + quoted(file) + " --out " + quoted(dir_ / "out") + " -j 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("s: 6 runs, estimated output at most "), std::string::npos) << r.err;
  const double actual = bytes_below(dir_ / "out");
  EXPECT_GT(actual, 6 * 4e5);  // each string in 4 files
  EXPECT_GE(e.total(), actual);
  EXPECT_LE(e.total(), 2 * actual);
}

// --- the limit -----------------------------------------------------------------------------

TEST(OutputLimitSize, SizesAreBytesOrPowersOf1024Or1000) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(io::parse_size("1000"), 1000.0);
  EXPECT_EQ(io::parse_size("2G"), 2.0 * (1 << 30));
  EXPECT_EQ(io::parse_size("2GiB"), 2.0 * (1 << 30));
  EXPECT_EQ(io::parse_size("500M"), 500.0 * (1 << 20));
  EXPECT_EQ(io::parse_size("1.5K"), 1536.0);
  EXPECT_EQ(io::parse_size("3GB"), 3e9);
  EXPECT_EQ(io::parse_size("1T"), 1099511627776.0);
  EXPECT_EQ(io::parse_size("0"), inf);
  EXPECT_EQ(io::parse_size("0G"), inf);
  EXPECT_EQ(io::parse_size("none"), inf);
  EXPECT_EQ(io::parse_size("0.5"), 1.0);  // a byte, not "no limit"
  EXPECT_FALSE(io::parse_size(std::string(400, '9')));  // beyond a double
  for (const char* bad : {"", "-1", "1X", "G", "1.2.3", "0x10", "inf", "nan", "1e9", " 1", "1 G", "2g"})
    EXPECT_FALSE(io::parse_size(bad)) << bad;
  EXPECT_EQ(io::limit_size(io::kDefaultMaxOutput), "1 GiB");
  EXPECT_EQ(io::limit_size(500.0 * (1 << 20)), "500 MiB");
  EXPECT_EQ(io::limit_size(1000), "1000 bytes");
}

// A 20000 s run at 1 ms, every cycle recorded: 2e7 rows of series.csv, some 9 GB.
json huge_run() {
  json j = paper("affine_nonadaptive");
  j["duration"] = 20000.0;
  return j;
}

TEST_F(OutputLimit, RunAndValidateRefuseASeriesAboveTheLimitWithExit2) {
  const fs::path file = descriptor("huge.json", huge_run());
  for (const std::string& command :
       {"run " + quoted(file) + " --out " + quoted(dir_ / "out"), "validate " + quoted(file)}) {
    const Result r = sgfpt(command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("error: /output: the run's files are estimated at up to 9.5 GB (series.csv 9.5 GB: 19 "
                         "numbers a row; "),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("above the output limit of 1 GiB per run; expected a shorter /duration, a larger "
                         "/output/every, or /output/format \"npy\" (8 bytes a number) or \"none\", or a higher "
                         "limit (--max-output 9G, or none)"),
              std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"huge.json", "stderr.txt", "stdout.txt"}));  // nothing else
  const Result v = sgfpt("validate " + quoted(file) + " --max-output 10G");
  EXPECT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.err.find("estimated series.csv: 20000001 rows (one per control cycle, plus the header) of 19 "
                       "numbers, at most 9.5 GB"), std::string::npos) << v.err;
}

TEST_F(OutputLimit, TheLimitIsGivenInBytesOrUnitsAndAStringCanExceedIt) {
  json j = paper("affine_adaptive");
  j["duration"] = 0.5;  // 501 rows: at most 238 kB of series.csv
  const fs::path small = descriptor("small.json", j);
  Result r = sgfpt("run " + quoted(small) + " --out " + quoted(dir_ / "a") + " -q --max-output 100K");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("above the output limit of 100 KiB per run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  for (const char* ok : {"300K", "307200", "1M", "none", "0"}) {
    r = sgfpt("run " + quoted(small) + " --out " + quoted(dir_ / "a") + " -q --force --max-output " + ok);
    if (!fs::exists(dir_ / "a")) r = sgfpt("run " + quoted(small) + " --out " + quoted(dir_ / "a") + " -q --max-output " + ok);
    EXPECT_EQ(r.status, 0) << ok << ": " << r.err;
  }
  for (const char* bad : {"-1", "12X", "lots"}) {
    r = sgfpt("run " + quoted(small) + " --out " + quoted(dir_ / "b") + " --max-output " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--max-output"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("expected a size in bytes"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "b"));
  // A 2 MB description: the files are mostly experiment.json, and the pointer is the string's.
  j["description"] = std::string(2'000'000, 'd');
  const fs::path described = descriptor("described.json", j);
  r = sgfpt("run " + quoted(described) + " --out " + quoted(dir_ / "c") + " --max-output 1M");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: /description: the run's files are estimated at up to 2.2 MB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("experiment.json 2.0 MB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected shorter strings (the longest, /description, is 2.0 MB), or a higher limit "
                       "(--max-output 3M, or none)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "c"));
  EXPECT_EQ(sgfpt("run " + quoted(described) + " --out " + quoted(dir_ / "c") + " -q --max-output 3M").status, 0);
}

TEST_F(OutputLimit, ASuiteRefusesEachRunAboveTheLimitBeforeWritingAnything) {
  json small = paper("affine_adaptive");
  small["duration"] = 0.1;
  small["name"] = "small";
  json big = huge_run();
  big["name"] = "big";
  const fs::path file = descriptor(
      "s.suite.json", {{"name", "s"},
                       {"experiments", {small, big}},
                       {"grid", {{"name", "g"}, {"base", big}, {"parameters", {{"/kinematics/lambda", {2, 3}}}}}}});
  for (const std::string& command : {"suite " + quoted(file) + " --out " + quoted(dir_ / "out"),
                                     "suite " + quoted(file) + " --out " + quoted(dir_ / "out") + " --engine batch",
                                     "validate " + quoted(file)}) {
    const Result r = sgfpt(command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    for (const char* run : {"error: /experiments/1: run 'big': /output: the run's files are estimated at up to 9.5 GB",
                            "error: /grid: run 'g-0000': /output: ", "error: /grid: run 'g-0001': /output: "})
      EXPECT_NE(r.err.find(run), std::string::npos) << run << "\n" << r.err;
    EXPECT_EQ(r.err.find("'small'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(--max-output 9G, or none)"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// --- a failed write ------------------------------------------------------------------------

// The time in "the run stopped there, at t = T s".
double stopped_at(const std::string& err) {
  std::smatch m;
  return std::regex_search(err, m, std::regex("the run stopped there, at t = ([0-9.e+]+) s")) ? std::stod(m[1])
                                                                                                : std::nan("");
}

// A file may not grow past 4 MiB: series.csv fails some 15 s into a 20000 s run (a minute of
// CPU had it run on), series.npy some 27 s in.
TEST_F(OutputLimit, ARunStopsAtTheFirstWriteThatFails) {
  json j = huge_run();
  const fs::path csv = descriptor("csv.json", j);
  j["output"] = {{"format", "npy"}};
  const fs::path npy = descriptor("npy.json", j);
  for (const auto& [file, series] : {std::pair{csv, "series.csv"}, std::pair{npy, "series.npy"}}) {
    const Result r = limited("run " + quoted(file) + " --out " + quoted(dir_ / "out") + " --max-output none", 4 << 20);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find((dir_ / "out" / series).string() + ": File too large; the run stopped there, at t = "),
              std::string::npos)
        << r.err;  // the run's own name, not its staging directory's
    EXPECT_LT(stopped_at(r.err), 60.0) << r.err;
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"csv.json", "npy.json", "stderr.txt", "stdout.txt"}));
  }
}

// In a suite, on either engine: exit 1, DIR resumable (no run directory, no summary.csv).
TEST_F(OutputLimit, ASuiteStopsAtTheFirstWriteThatFails) {
  const fs::path file = descriptor(
      "s.suite.json",
      {{"name", "s"}, {"grid", {{"name", "g"}, {"base", huge_run()}, {"parameters", {{"/plant/m", {0.5, 0.6}}}}}}});
  for (const char* engine : {"scalar", "batch"}) {
    SCOPED_TRACE(engine);
    const fs::path out = dir_ / engine;
    const Result r = limited("suite " + quoted(file) + " --out " + quoted(out) + " -j 1 -q --max-output none --engine " +
                                 engine, 4 << 20);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("series.csv: File too large; the run stopped there, at t = "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;  // the run's own name, not its staging one
    EXPECT_LT(stopped_at(r.err), 60.0) << r.err;
    EXPECT_EQ(entries(out), (std::vector<std::string>{io::kManifestName, io::kMarkerName, "inputs", "suite.json"}));
  }
}

}  // namespace

// The advice names what would shrink this run: not npy for a run already in npy, not a short
// description when the files are small but the limit smaller still.
TEST_F(OutputLimit, TheAdviceFitsTheRun) {
  json j = huge_run();
  j["output"] = {{"format", "npy"}};
  const fs::path npy = descriptor("npy.json", j);
  Result r = sgfpt("run " + quoted(npy) + " --out " + quoted(dir_ / "out"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: /output: "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("\"npy\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/output/format \"none\""), std::string::npos) << r.err;
  json small = paper("affine_adaptive");
  small["duration"] = 0.01;
  small["output"] = {{"format", "none"}};
  r = sgfpt("run " + quoted(descriptor("small.json", small)) + " --out " + quoted(dir_ / "out") + " --max-output 1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: /output: "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("shorter strings"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}
