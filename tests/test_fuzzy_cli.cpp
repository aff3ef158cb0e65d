// End-to-end (issue 7): `sgfpt fuzzy export`, the shipped experiments/fuzzy files, and the paper
// run with μs, μc read from them, whose series equals the built-in run's byte for byte.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <sgfpt/fuzzy/fuzzy_approximator.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/model_files.hpp>

namespace {

namespace fs = std::filesystem;
using namespace sgfpt;

const fs::path kSource = SGFPT_SOURCE_DIR;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class FuzzyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sgfpt_fuzzy_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int sgfpt(const std::string& args) const {
    const std::string command = std::string("'") + SGFPT_EXE + "' " + args + " > '" +
                                (dir_ / "stdout.txt").string() + "' 2> '" +
                                (dir_ / "stderr.txt").string() + "'";
    const int raw = std::system(command.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  std::string err() const { return slurp(dir_ / "stderr.txt"); }
  fs::path dir_;
};

// The shipped files are exactly what `sgfpt fuzzy export` writes for the paper's model.
TEST_F(FuzzyCli, ShippedFilesAreTheExportOfThePaperModel) {
  const fs::path paper = kSource / "experiments/paper/fully_soft_adaptive.json";
  for (const std::string format : {"fll", "fis"}) {
    ASSERT_EQ(sgfpt("fuzzy export '" + paper.string() + "' --format " + format + " --out '" +
                    (dir_ / format).string() + "'"),
              0)
        << err();
    for (const std::string name : {"mu_s", "mu_c"}) {
      const std::string file = name + "." + format;
      EXPECT_EQ(slurp(dir_ / format / file), slurp(kSource / "experiments/fuzzy" / file)) << file;
    }
  }
}

// Exporting a model object and importing the file gives the same evaluator.
TEST_F(FuzzyCli, ExportThenImportGivesTheSameEvaluator) {
  const fs::path model = dir_ / "model.json";
  std::ofstream(model) << R"({"kind": "fully_soft", "fuzzy": {
      "sin": {"membership": "triangle", "rules": 13, "range": [-2, 2.5]},
      "cos": {"membership": "gaussian", "rules": 7, "sigma": 0.6}}})";
  const ModelConfig m = io::parse_descriptor(
      {{"name", "m"}, {"duration", 1}, {"trajectory", {{"q1", {{"offset", 0}}}, {"q2", {{"offset", 0}}}}},
       {"controller", {{"model", nlohmann::json::parse(slurp(model))}}},
       {"integrator", {{"kind", "euler"}}}}).controller.model;
  for (const std::string function : {"sin", "cos"}) {
    const fs::path out = dir_ / (function + ".fll");
    ASSERT_EQ(sgfpt("fuzzy export '" + model.string() + "' --format fll --function " + function +
                    " --out '" + out.string() + "'"),
              0)
        << err();
    FuzzyPartition p;
    p.system = io::load_fuzzy_system(out);
    ASSERT_TRUE(p.system->compiled);
    const bool is_sin = function == "sin";
    auto f = [is_sin](double x) { return is_sin ? std::sin(x) : std::cos(x); };
    const FuzzyApproximator imported(p, f), original(is_sin ? m.fuzzy_sin : m.fuzzy_cos, f);
    double worst = 0.0;
    for (int i = 0; i <= 10000; ++i) {
      const double x = -4 + 8.5 * i / 10000.0;
      worst = std::max(worst, std::fabs(imported(x) - original(x)));
    }
    // Triangles: exact but within 1e-6 of a node (fuzzylite's tolerance), none of which these
    // inputs hit; gaussians: fuzzylite does not fire rules activated below 1e-6 (an error of
    // about 1e-6).
    EXPECT_LE(worst, is_sin ? 1e-12 : 5e-6) << function;
  }
}

TEST_F(FuzzyCli, ExportNeedsAFunctionOrADirectory) {
  const fs::path paper = kSource / "experiments/paper/fully_soft_adaptive.json";
  EXPECT_EQ(sgfpt("fuzzy export '" + paper.string() + "' --format fll"), 2);
  EXPECT_EQ(sgfpt("fuzzy export '" + paper.string() + "' --format xml --function sin"), 2);
  EXPECT_EQ(sgfpt("fuzzy export '" +
                  (kSource / "experiments/fuzzy/fully_soft_adaptive_fll.json").string() +
                  "' --format fis --function sin"),
            2);
  EXPECT_NE(err().find("read from a file"), std::string::npos) << err();
}

// The paper's fully_soft_adaptive run with μs, μc from the FLL and the FIS files: the compiled
// evaluator recognises the uniform partition and interpolates with the built-in's arithmetic,
// so the series are the same bytes (q1 never comes within fuzzylite's 1e-6 of a node).
TEST_F(FuzzyCli, PaperRunFromFilesEqualsTheBuiltinRun) {
  ASSERT_EQ(sgfpt("run -q '" + (kSource / "experiments/paper/fully_soft_adaptive.json").string() +
                  "' --out '" + (dir_ / "builtin").string() + "'"),
            0)
      << err();
  const std::string builtin = slurp(dir_ / "builtin/series.csv");
  ASSERT_FALSE(builtin.empty());
  for (const std::string format : {"fll", "fis"}) {
    const fs::path run = dir_ / format;
    ASSERT_EQ(sgfpt("run -q '" +
                    (kSource / ("experiments/fuzzy/fully_soft_adaptive_" + format + ".json")).string() +
                    "' --out '" + run.string() + "'"),
              0)
        << err();
    EXPECT_TRUE(slurp(run / "series.csv") == builtin) << format;
    // The resolved descriptor names the files absolutely, so it runs again from anywhere.
    const auto again = io::load_descriptor(run / "experiment.json");
    ASSERT_TRUE(again.controller.model.fuzzy_sin.system);
    EXPECT_EQ(fs::path(again.controller.model.fuzzy_sin.system->origin),
              (kSource / "experiments/fuzzy" / ("mu_s." + format)).lexically_normal());
  }
}

}  // namespace
