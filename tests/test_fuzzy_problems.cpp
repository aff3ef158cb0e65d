// Fuzzy files (issue: data safety, item 8): fuzzylite's own messages never reach stdout or
// stderr, and every problem it accepts silently (a rule naming a missing term, a term without
// parameters, a non-finite range, a term of an invalid shape: issue 33) or refuses is an exit-2
// error at the `file` key naming the file and, where it can be found, the line; the file's
// control characters are shown escaped.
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

// Input term `b` (line 5) and output term `d` (line 10) of a valid system, replaced by a case.
std::string shapes_fll(const std::string& b, const std::string& d) {
  return "Engine: shapes\nInputVariable: x\n  range: -1 1\n  term: a Triangle -1 0 1\n  term: " + b +
         "\nOutputVariable: y\n  range: -1 1\n  defuzzifier: WeightedAverage TakagiSugeno\n"
         "  term: c Constant 1\n  term: " + d +
         "\nRuleBlock: rules\n  activation: General\n  rule: if x is a then y is c\n"
         "  rule: if x is b then y is d\n";
}

// Issue 33: terms that fuzzylite evaluates without complaint, but not as their kind says.
TEST_F(FuzzyProblems, TermsOfAnInvalidShapeAreRefusedWithTheirLine) {
  struct Case {
    std::string b, d;
    std::size_t line;
    std::string what;
  };
  const std::vector<Case> refused = {
      {"b Triangle 1 0 -1", "d Constant 0", 5,
       "term 'b' (Triangle) of input variable 'x' has vertices 1 0 -1; expected a <= b <= c"},
      {"b Triangle 0 1 0.5", "d Constant 0", 5,
       "term 'b' (Triangle) of input variable 'x' has vertices 0 1 0.5; expected a <= b <= c"},
      {"b Trapezoid 0 1 0.5 2", "d Constant 0", 5,
       "term 'b' (Trapezoid) of input variable 'x' has vertices 0 1 0.5 2; expected a <= b <= c <= d"},
      {"b Gaussian 0 0", "d Constant 0", 5,
       "term 'b' (Gaussian) of input variable 'x' has standard deviation 0; expected a number > 0"},
      {"b Gaussian 0 -0.5", "d Constant 0", 5,
       "term 'b' (Gaussian) of input variable 'x' has standard deviation -0.5; expected a number > 0"},
      {"b Bell 0 0 2", "d Constant 0", 5,
       "term 'b' (Bell) of input variable 'x' has width 0; expected a number > 0"},
      {"b Bell 0 -1 2", "d Constant 0", 5,
       "term 'b' (Bell) of input variable 'x' has width -1; expected a number > 0"},
      {"b Triangle 0 0.5 1", "d Linear 1 2 3", 10,
       "term 'd' (Linear) of output variable 'y' has 3 coefficients '1 2 3'; expected at most 2 "
       "(one per input variable and a constant)"},
  };
  for (const Case& c : refused) {
    SCOPED_TRACE(c.b + " / " + c.d);
    const fs::path file = write("shape.fll", shapes_fll(c.b, c.d));
    const Result r = validate(file.string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "error: /controller/model/fuzzy/sin/file: " + file.string() + ":" +
                         std::to_string(c.line) + ": " + c.what + "\n");
  }
  // The edge cases stay valid: equal vertices, a bell of negative slope (MATLAB's upside-down
  // bell), a Linear term with one coefficient per input and without the constant.
  for (const auto& [b, d] : std::vector<std::pair<std::string, std::string>>{
           {"b Triangle 0 0 1", "d Linear 1 2"},
           {"b Triangle 0 0 0", "d Linear 2"},
           {"b Trapezoid -1 -1 1 1", "d Constant 0"},
           {"b Bell 0 1 -2", "d Constant 0"},
           {"b Gaussian 0 1e-300", "d Constant 0"}}) {
    SCOPED_TRACE(b + " / " + d);
    const Result r = validate(write("ok.fll", shapes_fll(b, d)).string());
    EXPECT_EQ(r.status, 0) << r.err;
  }
  // MATLAB FIS: the same check, at the MF's line.
  const std::string fis =
      "[System]\nName='s'\nType='sugeno'\nDefuzzMethod='wtaver'\n"
      "[Input1]\nName='x'\nRange=[-1 1]\nNumMFs=2\nMF1='a':'trimf',[-1 0 1]\nMF2='b':'trimf',[1 0 -1]\n"
      "[Output1]\nName='y'\nRange=[-1 1]\nNumMFs=1\nMF1='c':'constant',[1]\n"
      "[Rules]\n1, 1 (1) : 1\n2, 1 (1) : 1\n";
  const fs::path file = write("shape.fis", fis);
  const Result r = validate(file.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":10: term 'b' (Triangle) of input variable 'x' has "
                                       "vertices 1 0 -1; expected a <= b <= c"),
            std::string::npos) << r.err;
}

// Issue 33: a file's escape sequences reach the terminal only escaped.
TEST_F(FuzzyProblems, ControlCharactersOfTheFileAreShownEscaped) {
  const std::string esc = "\x1b[2J\x1b]0;owned\x07";
  for (const std::string& text :
       {shapes_fll("b Triangle 0 0.5 1", "d Constant 0") + "  rule: if x is " + esc + "z then y is c\n",
        shapes_fll("b " + esc + "Tri 0 1 2", "d Constant 0")}) {
    const Result r = validate(write("esc.fll", text).string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\\x1b[2J\\x1b]0;owned\\x07"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // `fuzzy eval` prints the same message.
  const Result r = sgfpt("fuzzy eval " + cli_test::quoted(dir_ / "esc.fll") + " --at 0");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\\x1b[2J"), std::string::npos) << r.err;
}

}  // namespace
