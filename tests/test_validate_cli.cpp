// `sgfpt validate` of suites and accuracy studies, end to end: the kind is recognised by the
// file's keys, stdout is one JSON document (the suite.json / study.json the running commands
// write), stderr the run count and work; bad input exits 2 naming the pointer, writing nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "suite_test_util.hpp"
#include <sgfpt/accuracy/accuracy.hpp>

namespace {

using cli_test::quoted;
using cli_test::Result;
using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kSource = SGFPT_SOURCE_DIR;

class ValidateCli : public cli_test::ScratchTest {
 protected:
  // A grid suite over /kinematics/lambda of the quick base descriptor.
  fs::path grid_suite(const std::string& values, const std::string& extra = "") const {
    return write("g.suite.json", R"({"name": "g", )" + extra + R"("grid": {"base": )" +
                                     suite_test::quick_base(1.0, 10) +
                                     R"(, "parameters": {"/kinematics/lambda": )" + values + "}}}");
  }
};

TEST_F(ValidateCli, PaperSuiteIsTheSuiteJsonThatSuiteWrites) {
  const fs::path suite = kSource / "experiments/paper.suite.json";
  const Result v = sgfpt("validate " + quoted(suite));
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.err.find("suite 'paper': 6 runs\n"), std::string::npos) << v.err;
  // 6 runs of 10 s at a 1 ms period, euler 1e-4 s: 10 substeps a cycle.
  EXPECT_NE(v.err.find("estimated work: 60000 control cycles in all; 6 fixed-step runs: 600000 "
                       "integrator steps"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("estimated output: 60006 series rows in all"), std::string::npos) << v.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  const Result s = sgfpt("suite " + quoted(suite) + " --out " + quoted(dir_ / "out") + " -q -j 2");
  ASSERT_EQ(s.status, 0) << s.err;
  // suite.json is the resolved suite plus, last, the provenance of the session that wrote it
  // (host, build, time): compared without it.
  nlohmann::ordered_json written = nlohmann::ordered_json::parse(cli_test::slurp(dir_ / "out/suite.json"));
  ASSERT_TRUE(written.contains("provenance"));
  written.erase("provenance");
  EXPECT_EQ(json::parse(v.out), json::parse(written.dump()));
  EXPECT_EQ(v.out, written.dump(2) + "\n");  // byte for byte, too
}

TEST_F(ValidateCli, ShowPrintsTheFirstRunsResolved) {
  const fs::path suite = grid_suite("[2, 4, 6]");
  const Result plain = sgfpt("validate " + quoted(suite));
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_NE(plain.err.find("suite 'g': 3 runs\n"), std::string::npos) << plain.err;
  const Result r = sgfpt("validate " + quoted(suite) + " --show 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(r.out);  // still one JSON document
  EXPECT_EQ(doc["suite"], json::parse(plain.out));
  ASSERT_EQ(doc["runs"].size(), 2u) << r.out;
  EXPECT_EQ(doc["runs"][0]["id"], "grid-0000");
  EXPECT_EQ(doc["runs"][1]["id"], "grid-0001");
  const json& d = doc["runs"][1]["descriptor"];
  EXPECT_EQ(d["name"], "quick-grid-0001");
  EXPECT_EQ(d["kinematics"]["lambda"], 4.0);
  EXPECT_EQ(d["controller"]["period"], 1e-3);  // resolved: defaults filled in
  // More than there are: all of them.
  const Result all = sgfpt("validate " + quoted(suite) + " --show 10");
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(json::parse(all.out)["runs"].size(), 3u);
}

TEST_F(ValidateCli, BadGeneratedDescriptorNamesItsPointer) {
  const Result r = sgfpt("validate " + quoted(grid_suite("[2, -4]")));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: /grid/parameters/~1kinematics~1lambda/1: run 'grid-0001'"),
            std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(ValidateCli, RunAndWorkLimitsAsSuiteHasThem) {
  const fs::path suite = grid_suite("[2, 4, 6]");
  const Result over = sgfpt("validate " + quoted(suite) + " --max-runs 2");
  EXPECT_EQ(over.status, 2) << over.err;
  EXPECT_NE(over.err.find("more than 2 runs"), std::string::npos) << over.err;
  EXPECT_TRUE(over.out.empty()) << over.out;
  const Result ran = sgfpt("suite " + quoted(suite) + " --max-runs 2 --out " + quoted(dir_ / "o"));
  EXPECT_EQ(ran.status, 2);
  EXPECT_EQ(ran.err, over.err);  // refused the same way

  const fs::path huge = write("h.suite.json", R"({"name": "h", "grid": {"base": )" +
                                                  suite_test::quick_base(1.0, 10) +
                                                  R"(, "parameters": {"/duration": [1, 1e9]}}})");
  const Result limited = sgfpt("validate " + quoted(huge));
  EXPECT_EQ(limited.status, 2) << limited.err;
  EXPECT_NE(limited.err.find("error: /grid/parameters/~1duration/1: run 'grid-0001'"), std::string::npos)
      << limited.err;
  const Result free = sgfpt("validate --no-work-limit --max-output none " + quoted(huge));
  ASSERT_EQ(free.status, 0) << free.err;
  EXPECT_NE(free.err.find("1000000001000 control cycles in all"), std::string::npos) << free.err;
}

TEST_F(ValidateCli, MonteCarloOfManyRunsIsCounted) {
  const fs::path suite = write("mc.suite.json", R"({"name": "mc", "monte_carlo": {"base": )" +
                                                    suite_test::quick_base(1.0, 10) +
                                                    R"(, "samples": 20000, "seed": 3, "parameters": )"
                                                    R"({"/plant/m": {"uniform": [0.4, 0.6]}}}})");
  const Result r = sgfpt("validate " + quoted(suite));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("suite 'mc': 20000 runs\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("estimated work: 20000000 control cycles in all"), std::string::npos) << r.err;
}

TEST_F(ValidateCli, StudyIsItsStudyJson) {
  for (const auto& e : fs::directory_iterator(kSource / "experiments/studies")) {
    SCOPED_TRACE(e.path().string());
    const Result r = sgfpt("validate " + quoted(e.path()));
    ASSERT_EQ(r.status, 0) << r.err;
    const sgfpt::accuracy::AccuracyStudy study = sgfpt::accuracy::load_study(e.path());
    EXPECT_EQ(r.out, sgfpt::accuracy::to_json(study).dump(2) + "\n");  // as write_study writes it
    std::size_t runs = 1 + study.modes.size();
    for (const auto& c : study.candidates) runs += c.settings.size() * study.modes.size();
    EXPECT_NE(r.err.find("accuracy study '" + study.name + "': " + std::to_string(runs) + " runs"),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("estimated work: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("estimated output: about "), std::string::npos) << r.err;
  }
  const fs::path study = kSource / "experiments/studies/fully_soft_adaptive.accuracy.json";
  const Result shown = sgfpt("validate " + quoted(study) + " --show 2");
  ASSERT_EQ(shown.status, 0) << shown.err;
  const json doc = json::parse(shown.out);
  ASSERT_EQ(doc["runs"].size(), 2u);
  EXPECT_EQ(doc["runs"][0]["mode"], "closed_loop");
  EXPECT_EQ(doc["runs"][0]["descriptor"]["integrator"], doc["study"]["reference"]);
  // The study first, then its runs, as for a suite.
  EXPECT_LT(shown.out.find("\"study\""), shown.out.find("\"runs\""));
}

TEST_F(ValidateCli, ShowOnADescriptorIsRefused) {
  const fs::path d = kSource / "experiments/paper/affine_adaptive.json";
  const Result r = sgfpt("validate " + quoted(d) + " --show 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--show N applies to suites and studies"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(ValidateCli, NeitherKindIsRefused) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {R"({"nme": "x", "foo": 1})", "is neither a descriptor, a suite nor an accuracy study"},
      {R"({"name": "x"})", "is neither a descriptor, a suite nor an accuracy study"},
      {"[1, 2]", "expected a descriptor, a suite or an accuracy study (a JSON object), got an array"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const Result r = sgfpt("validate " + quoted(write("x.json", c.text)));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("error: /: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  const Result hint = sgfpt("validate " + quoted(write("y.json", R"({"nme": "x", "experiment_": 1})")));
  EXPECT_NE(hint.err.find("error: /experiment_: unknown key 'experiment_'; did you mean"), std::string::npos)
      << hint.err;
}

}  // namespace
