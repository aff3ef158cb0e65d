// Bad input that was an internal error or a vague message (issue 33, minor items): a grid or
// Monte Carlo pointer whose array index is 2^64 or more, negative, with a leading zero, "-" or
// past the end is exit 2 at the parameter (nlohmann's contains() threw, exit 1 "internal
// error"); a bad SGFPT_BATCH_TARGET is exit 2 naming the variable, its value and the valid ones
// before anything is written; an integer out of range names both ends of the range (the type's
// too: /output/every is an int).
#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/suite/suite.hpp>

namespace {

namespace fs = std::filesystem;
namespace io = sgfpt::io;
namespace suite = sgfpt::suite;
using cli_test::quoted;
using cli_test::Result;
using nlohmann::json;
using nlohmann::ordered_json;

json base() {
  json j = json::parse(cli_test::slurp(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json"));
  j["duration"] = 0.01;
  return j;
}

// A grid block (or a Monte Carlo one) over `pointer`.
ordered_json suite_over(const std::string& pointer, bool monte_carlo) {
  if (monte_carlo)
    return {{"name", "s"},
            {"monte_carlo", {{"name", "mc"}, {"base", base()}, {"samples", 2}, {"seed", 1},
                             {"parameters", {{pointer, {{"uniform", {0.0, 1.0}}}}}}}}};
  return {{"name", "s"}, {"grid", {{"name", "g"}, {"base", base()}, {"parameters", {{pointer, {1.0, 2.0}}}}}}};
}

// The issues of loading the suite (none when it loads).
std::vector<io::Issue> issues_of(const ordered_json& s) {
  try {
    (void)suite::Suite::from_json(s, fs::current_path());
  } catch (const io::DescriptorError& e) {
    return e.issues();
  }
  return {};
}

TEST(SuitePointers, AnArrayIndexThatNamesNoElementIsRefusedAtTheParameter) {
  const std::string q = "/initial_state/q/";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {q + "18446744073709551616", "'18446744073709551616' is past the end of the array /initial_state/q (2 elements)"},
      {q + "18446744073709551615", "'18446744073709551615' is past the end of the array /initial_state/q (2 elements)"},
      {q + "99999999999999999999999", "'99999999999999999999999' is past the end of the array /initial_state/q"},
      {q + "2", "'2' is past the end of the array /initial_state/q (2 elements)"},
      {q + "-1", "'-1' is not an index of the array /initial_state/q"},
      {q + "01", "'01' has a leading zero (RFC 6901 array indices have none)"},
      {q + "-", "'-' is past the end of the array /initial_state/q"},
      {"/trajectory/q1/terms/18446744073709551616/amplitude",
       "'18446744073709551616' is past the end of the array /trajectory/q1/terms (1 element); expected an index in [0, 0]"},
  };
  for (const bool mc : {false, true})
    for (const auto& [pointer, why] : cases) {
      SCOPED_TRACE(pointer + (mc ? " (monte carlo)" : " (grid)"));
      const std::vector<io::Issue> issues = issues_of(suite_over(pointer, mc));
      ASSERT_EQ(issues.size(), 1u);
      EXPECT_EQ(issues[0].pointer, std::string(mc ? "/monte_carlo" : "/grid") + "/parameters/" +
                                       io::detail::pointer_token(pointer));
      EXPECT_NE(issues[0].message.find("'" + pointer + "' does not exist in the base descriptor (with its defaults): " + why),
                std::string::npos) << issues[0].message;
    }
  // The valid ones still work; an index of an object's key is a key.
  EXPECT_TRUE(issues_of(suite_over(q + "1", false)).empty());
  EXPECT_TRUE(issues_of(suite_over(q + "0", true)).empty());
  EXPECT_TRUE(issues_of(suite_over("/trajectory/q1/terms/0/omega", false)).empty());
}

class InputErrorsCli : public cli_test::ScratchTest {};

TEST_F(InputErrorsCli, AHugeIndexIsExitTwoNotAnInternalError) {
  const fs::path file = write("s.suite.json", suite_over("/initial_state/q/18446744073709551616", false).dump());
  for (const std::string& command : {"validate " + quoted(file), "suite " + quoted(file) + " --out " + quoted(dir_ / "out")}) {
    const Result r = sgfpt(command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("error: /grid/parameters/~1initial_state~1q~118446744073709551616: "), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(InputErrorsCli, ABadBatchTargetIsExitTwoBeforeAnythingIsWritten) {
  const fs::path file = write("s.suite.json", suite_over("/kinematics/lambda", false).dump());
  const std::string suite = "suite " + quoted(file) + " --out " + quoted(dir_ / "out") + " -q";
  const Result r = sgfpt(suite + " --engine batch");
  ASSERT_EQ(r.status, 0) << r.err;  // the variable unset: the widest target
  fs::remove_all(dir_ / "out");
  const std::string bad = "env SGFPT_BATCH_TARGET=avx9000 " + quoted(SGFPT_EXE) + " " + suite + " --engine batch";
  const fs::path err = dir_ / "err.txt";
  const int raw = std::system((bad + " 2> " + quoted(err)).c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  const std::string text = cli_test::slurp(err);
  EXPECT_EQ(text.find("internal error"), std::string::npos) << text;
  EXPECT_NE(text.find("error: SGFPT_BATCH_TARGET='avx9000' is not a batch target this CPU runs; expected one of sse2"),
            std::string::npos) << text;
  EXPECT_NE(text.find("or leave it unset for the widest"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // The scalar engine does not read it.
  const std::string scalar = "env SGFPT_BATCH_TARGET=avx9000 " + quoted(SGFPT_EXE) + " " + suite;
  EXPECT_EQ(std::system(scalar.c_str()), 0);
}

TEST_F(InputErrorsCli, AnIntegerOutOfRangeNamesBothEnds) {
  const std::vector<std::tuple<std::string, json, std::string>> cases = {
      {"/output/every", 2147483648LL, "/output/every: expected an integer in [1, 2147483647], got 2147483648"},
      {"/output/every", 0, "/output/every: expected an integer in [1, 2147483647], got 0"},
      {"/output/every", 2.5, "/output/every: expected an integer in [1, 2147483647], got 2.5"},
      {"/controller/sensor/delay", 1000001, "/controller/sensor/delay: expected an integer in [0, 1000000], got 1000001"},
      {"/controller/model/fuzzy/sin/rules", 1, "/controller/model/fuzzy/sin/rules: expected an integer in [2, 100000], got 1"},
  };
  for (const auto& [pointer, value, message] : cases) {
    json j = base();
    j[json::json_pointer(pointer)] = value;
    const Result r = sgfpt("validate " + quoted(write("d.json", j.dump())));
    EXPECT_EQ(r.status, 2) << pointer;
    EXPECT_NE(r.err.find("error: " + message), std::string::npos) << r.err;
  }
  json cvode = base();
  cvode["integrator"] = {{"kind", "cvode"}, {"max_steps", 1e20}};
  const Result r = sgfpt("validate " + quoted(write("d.json", cvode.dump())));
  EXPECT_NE(r.err.find("error: /integrator/max_steps: expected an integer in [1, 9223372036854775807], got 1e+20"),
            std::string::npos) << r.err;
  const fs::path file = write("s.suite.json", suite_over("/kinematics/lambda", false).dump());
  const Result jobs = sgfpt("suite " + quoted(file) + " --out " + quoted(dir_ / "out") + " -j 99999999999");
  EXPECT_EQ(jobs.status, 2);
  EXPECT_NE(jobs.err.find("--jobs: Value 99999999999 not in range 0 to 2147483647"), std::string::npos) << jobs.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
