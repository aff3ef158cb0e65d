// Issue 33 (M4, item 3): a fuzzy file is loaded once per content however many runs name it
// (io::load_fuzzy_system's cache), a changed file is loaded anew, the cache is bounded; and a
// signal during the load of a big file stops `fuzzy eval`, `validate`, `run` and `suite` within
// about a second, exit 130 / 143, nothing written.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "descriptor_cases.hpp"
#include "signal_test_util.hpp"
#include <sgfpt/fuzzy/membership.hpp>
#include <sgfpt/fuzzy_io/fuzzy_export.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/model_files.hpp>


namespace {

namespace fs = std::filesystem;
using namespace sgfpt;
using nlohmann::json;

double sine(double x) { return std::sin(x); }

// The built-in triangle partition of sin on [-range, range] with `rules` rules, as FLL.
std::string partition_fll(int rules, double range = std::numbers::pi) {
  FuzzyPartition p;
  p.membership = MembershipConfig(MembershipConfig::of<TriangleMembership>());
  p.rules = rules;
  p.range = {-range, range};
  return fuzzy_io::export_fuzzy(p, sine, fuzzy_io::FuzzyFormat::fll, "mu_s", "test");
}

class FuzzyLoad : public cli_test::ScratchTest {};

TEST_F(FuzzyLoad, EveryDescriptorNamingAFileSharesOneLoad) {
  const fs::path file = write("mu.fll", partition_fll(9));
  const auto first = io::load_fuzzy_system(file);
  EXPECT_EQ(io::load_fuzzy_system(file).get(), first.get());
  // Two descriptors (as two runs of a suite are), on two threads.
  json j = descriptor_cases::base_descriptor();
  j["controller"]["model"]["fuzzy"]["sin"] = {{"file", file.string()}};
  std::vector<std::shared_ptr<const FuzzySystem>> seen(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i)
    threads.emplace_back([&, i] { seen[i] = io::parse_descriptor(j).controller.model.fuzzy_sin.system; });
  for (std::thread& t : threads) t.join();
  for (const auto& s : seen) EXPECT_EQ(s.get(), first.get());
}

TEST_F(FuzzyLoad, AChangedFileIsLoadedAnew) {
  const fs::path file = write("mu.fll", partition_fll(9, 3.0));
  const auto before = io::load_fuzzy_system(file);
  EXPECT_EQ(before->input_range[1], 3.0);
  write("mu.fll", partition_fll(9, 2.0));  // the same path, another content
  const auto after = io::load_fuzzy_system(file);
  EXPECT_NE(after.get(), before.get());
  EXPECT_EQ(after->input_range[1], 2.0);
  write("mu.fll", "Engine: broken\n");  // an error is the file's too
  EXPECT_THROW((void)io::load_fuzzy_system(file), fuzzy_io::FuzzyFileError);
  write("mu.fll", partition_fll(9, 2.0));
  EXPECT_EQ(io::load_fuzzy_system(file)->input_range[1], 2.0);
}

TEST_F(FuzzyLoad, TheCacheKeepsAFewFilesOnly) {
  const fs::path first = write("f0.fll", partition_fll(9));
  const auto kept = io::load_fuzzy_system(first);  // held, so that its address stays taken
  for (int i = 1; i <= 8; ++i)  // eight more files push the first out
    (void)io::load_fuzzy_system(write("f" + std::to_string(i) + ".fll", partition_fll(9 + i)));
  EXPECT_NE(io::load_fuzzy_system(first).get(), kept.get());
}


TEST_F(FuzzyLoad, ASignalDuringTheLoadOfABigFileStopsEveryCommand) {
  // 1e5 rules, 16 MB: the load takes a second or more; fuzzylite's own importer took minutes.
  const std::string text = partition_fll(100000);
  const fs::path big = write("big.fll", text);
  json d = descriptor_cases::base_descriptor();
  d["controller"]["model"]["kind"] = "fully_soft";
  d["controller"]["model"]["fuzzy"]["sin"] = {{"file", "big.fll"}};
  write("d.json", d.dump());
  json s = {{"name", "s"}, {"grid", {{"name", "g"}, {"base", d},
                                     {"parameters", {{"/controller/adaptation/A", {-1.0, -2.0}}}}}}};
  write("s.suite.json", s.dump());
  struct Case {
    std::string args;
    int signal;
  };
  const std::vector<Case> cases = {{"fuzzy eval big.fll --at 0", SIGINT},
                                   {"validate d.json", SIGTERM},
                                   {"run d.json --out run", SIGINT},
                                   {"suite s.suite.json --out suite", SIGTERM}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    signal_test::Child child = signal_test::Child::sgfpt(c.args, dir_);
    ASSERT_GT(child.pid, 0);
    // Once the file is read, the parse begins: signal then.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (child.bytes_read() < static_cast<long long>(text.size()) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_GE(child.bytes_read(), static_cast<long long>(text.size())) << "the file was never read";
    const auto sent = std::chrono::steady_clock::now();
    ::kill(child.pid, c.signal);
    const int code = child.wait_for(10.0);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    const std::string err = cli_test::slurp(child.err);
    ASSERT_NE(code, -1) << "still running 10 s after the signal";
    EXPECT_EQ(code, 128 + c.signal) << err;
    EXPECT_LT(took, 3.0) << "stopped " << took << " s after the signal";
    EXPECT_NE(err.find(std::string("interrupted by ") + (c.signal == SIGINT ? "SIGINT" : "SIGTERM") +
                       ": reading '"), std::string::npos) << err;
    EXPECT_NE(err.find("big.fll' stopped"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir_ / "run"));
    EXPECT_FALSE(fs::exists(dir_ / "suite"));
  }
}

}  // namespace
