// Fuzzy files (issue: data safety, item 8): fuzzylite's own messages never reach stdout or
// stderr, and every problem it accepts silently (a rule naming a missing term, a term without
// parameters, a non-finite range) or refuses is an exit-2 error at the `file` key naming the
// file and, where it can be found, the line.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_test_util.hpp"
#include "descriptor_cases.hpp"
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/io/model_files.hpp>

namespace {

namespace fs = std::filesystem;
namespace fuzzy_io = sgfpt::fuzzy_io;
namespace io = sgfpt::io;
using nlohmann::json;
using sgfpt::descriptor_cases::base_descriptor;
using sgfpt::descriptor_cases::fuzzy_data;

using cli_test::Result;
using cli_test::slurp;

class FuzzyProblems : public cli_test::ScratchTest {
 protected:
  // `sgfpt validate` of the base descriptor with /controller/model/fuzzy/sin/file = file.
  Result validate(const std::string& file) const {
    json j = base_descriptor();
    j["controller"]["model"]["fuzzy"]["sin"] = {{"file", file}};
    return sgfpt("validate " + cli_test::quoted(write("d.json", j.dump())));
  }
};

TEST_F(FuzzyProblems, ValidateExitsTwoWithNothingOnStdout) {
  const std::string pointer = "error: /controller/model/fuzzy/sin/file: ";
  for (const char* name : {"missing_term_rule.fll", "term_without_parameters.fll",
                           "term_without_parameters.fis", "nan_range.fll",
                           "unknown_defuzzifier.fll", "bad_parse.fll", "not_ready.fll"}) {
    SCOPED_TRACE(name);
    const Result r = validate(fuzzy_data(name));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");  // fuzzylite used to print a syntax error here (and exit 0)
    EXPECT_EQ(r.err.rfind(pointer, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(fuzzy_data(name)), std::string::npos) << r.err;
    std::istringstream lines(r.err);  // every line is one of ours
    for (std::string line; std::getline(lines, line);)
      EXPECT_EQ(line.rfind("error: ", 0), 0u) << line;
  }
}

TEST_F(FuzzyProblems, TheRuleIsNamedWithItsLineAndFuzzylitesReason) {
  try {
    (void)io::load_fuzzy_system(fuzzy_data("missing_term_rule.fll"));
    FAIL() << "accepted";
  } catch (const fuzzy_io::FuzzyFileError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(fuzzy_data("missing_term_rule.fll") + ":12: rule 'if x is b then y is c' "
                      "is invalid: fuzzylite: ", 0), 0u) << m;
    EXPECT_EQ(m.find("if x is a"), std::string::npos) << "the valid rule is not named: " << m;
  }
}

TEST_F(FuzzyProblems, ValidFilesStaySilentEvenWhenFuzzyliteWouldLog) {
  // `accumulation:` is obsolete: fuzzylite logs three lines on stdout when it reads it.
  std::string text = slurp(fuzzy_data("mamdani.fll"));
  const std::size_t at = text.find("aggregation:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("aggregation:").size(), "accumulation:");
  std::ofstream(dir_ / "old.fll") << text;
  for (const std::string& file :
       {(dir_ / "old.fll").string(), std::string(SGFPT_SOURCE_DIR) + "/experiments/fuzzy/mu_s.fis"}) {
    SCOPED_TRACE(file);
    const Result r = validate(file);
    ASSERT_EQ(r.status, 0) << r.err;
    const json printed = json::parse(r.out);  // nothing but the resolved descriptor
    EXPECT_EQ(printed["controller"]["model"]["fuzzy"]["sin"]["file"], fs::path(file).lexically_normal().string());
  }
}

}  // namespace
