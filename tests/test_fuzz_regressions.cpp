// Replays the inputs the fuzzers found (tests/fuzz_regressions/{descriptor,suite}/, one file
// each, issue 8) and the seed descriptors of experiments/ through the fuzzers' own entry points
// (fuzz/fuzz_entry.hpp): each is accepted or rejected with a DescriptorError, nothing else.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_entry.hpp"

namespace {

namespace fs = std::filesystem;
using sgfpt::fuzz::Outcome;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && !e.path().filename().string().starts_with(".")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

const fs::path kRegressions = fs::path(SGFPT_SOURCE_DIR) / "tests" / "fuzz_regressions";

TEST(FuzzRegressions, DescriptorInputsAreAcceptedOrRejected) {
  for (const fs::path& f : files_in(kRegressions / "descriptor")) {
    SCOPED_TRACE(f.filename().string());
    EXPECT_NO_THROW((void)sgfpt::fuzz::check_descriptor(slurp(f)));
  }
}

TEST(FuzzRegressions, SuiteInputsAreAcceptedOrRejected) {
  for (const fs::path& f : files_in(kRegressions / "suite")) {
    SCOPED_TRACE(f.filename().string());
    EXPECT_NO_THROW((void)sgfpt::fuzz::check_suite(slurp(f)));
  }
}

// Inputs whose fix belongs to a file another change owns wait in pending/ (README.md there
// says what each needs); once fixed they move to descriptor/ or suite/ and are replayed above.
TEST(FuzzRegressions, PendingInputs) {
  std::string names;
  for (const char* kind : {"descriptor", "suite"})
    for (const fs::path& f : files_in(kRegressions / "pending" / kind)) {
      names += ' ';  // not " " + string: GCC 12 warns (-Wrestrict) falsely on that
      names += f.filename().string();
    }
  if (!names.empty()) GTEST_SKIP() << "not replayed until fixed (tests/fuzz_regressions/pending/):" << names;
}

// The paper's descriptors reach the end of the entry point (accepted, invariants checked).
TEST(FuzzRegressions, PaperDescriptorsAreAccepted) {
  const auto files = files_in(fs::path(SGFPT_SOURCE_DIR) / "experiments" / "paper");
  ASSERT_EQ(files.size(), 6u);
  for (const fs::path& f : files) EXPECT_EQ(sgfpt::fuzz::check_descriptor(slurp(f)), Outcome::accepted) << f;
}

TEST(FuzzRegressions, HarnessSkipsFileNamesThatCouldReachOutside) {
  using sgfpt::fuzz::names_a_path;
  using nlohmann::json;
  EXPECT_TRUE(names_a_path(json::parse(R"({"a": {"file": "/dev/zero"}})")));
  EXPECT_TRUE(names_a_path(json::parse(R"({"experiments": ["x", "../y"]})")));
  EXPECT_TRUE(names_a_path(json::parse(R"({"grid": {"base": "/etc/passwd"}})")));
  EXPECT_TRUE(names_a_path(json::parse(R"({"grid": {"parameters": {"/p": [{"file": "a"}, "/dev/stdin"]}}})")));
  EXPECT_FALSE(names_a_path(json::parse(R"({"description": "m/s", "a": {"file": "mu_s.fll"}})")));
  EXPECT_EQ(sgfpt::fuzz::check_descriptor(R"({"name": "x", "a": {"file": "/dev/zero"}})"), Outcome::skipped);
}

}  // namespace
