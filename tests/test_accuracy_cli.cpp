// End to end: `sgfpt accuracy STUDY.json --out DIR` rejects bad studies (exit 2, the JSON
// pointer on stderr, nothing written) and runs a short study into its files.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

class AccuracyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) if (c == '/') c = '_';
    dir_ = fs::temp_directory_path() / ("sgfpt_accuracy_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int sgfpt(const std::string& args) {
    const std::string cmd = std::string("'") + SGFPT_EXE + "' " + args + " >'" +
                            (dir_ / "stdout.txt").string() + "' 2>'" + (dir_ / "stderr.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    err_ = read_text(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path write(const std::string& name, const nlohmann::json& j) {
    std::ofstream(dir_ / name) << j.dump(2);
    return dir_ / name;
  }

  fs::path dir_;
  std::string err_;
};

// A 1 s paper-like run. Its period is 0.02 s (the paper's is 1e-3 s) so that RK4's largest
// steps are large enough for its error to stand above round-off and the reference: at the
// paper's period RK4 is already at ~1e-12 rad with its largest admissible step.
nlohmann::json short_experiment() {
  return nlohmann::json::parse(R"({
    "name": "short", "duration": 1.0,
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "controller": {"period": 0.02, "model": {"kind": "affine"}},
    "integrator": {"kind": "euler", "step": 1e-3}})");
}

nlohmann::json valid_study() {
  return {{"name", "short_study"},
          {"experiment", short_experiment()},
          {"candidates",
           {{{"kind", "euler"}, {"steps", {2e-3, 1e-3, 5e-4, 2.5e-4}}},
            {{"kind", "rk4"}, {"steps", {2e-2, 1e-2, 5e-3, 2.5e-3}}},
            {{"kind", "cvode"}, {"method", "bdf"}, {"rtols", {1e-6, 1e-8}}, {"atol", 1e-12}},
            {{"kind", "cvode"}, {"label", "starved"}, {"max_steps", 1}, {"rtols", {1e-10}}}}},
          {"modes", {"closed_loop", "open_loop"}}};
}

struct BadCase {
  const char* what;
  const char* pointer;  // expected after "error: "
  nlohmann::json (*edit)(nlohmann::json);
};

const BadCase kBadCases[] = {
    {"unknown key", "/candidate:", [](nlohmann::json s) { s["candidate"] = 1; return s; }},
    {"no candidates", "/:", [](nlohmann::json s) { s.erase("candidates"); return s; }},
    {"step not dividing the period", "/candidates/0/steps/1:",
     [](nlohmann::json s) { s["candidates"][0]["steps"][1] = 3e-3; return s; }},
    {"rtols on euler", "/candidates/0/rtols:",
     [](nlohmann::json s) { s["candidates"][0]["rtols"] = {1e-6}; return s; }},
    {"single step", "/candidates/0/step:",
     [](nlohmann::json s) { s["candidates"][0]["step"] = 1e-3; return s; }},
    {"negative rtol", "/candidates/2/rtols/1:",
     [](nlohmann::json s) { s["candidates"][2]["rtols"][1] = -1e-8; return s; }},
    {"unknown method", "/candidates/2/method:",
     [](nlohmann::json s) { s["candidates"][2]["method"] = "adam"; return s; }},
    {"unknown kind", "/candidates/0/kind:",
     [](nlohmann::json s) { s["candidates"][0]["kind"] = "eulr"; return s; }},
    {"unknown table", "/candidates/0/table:",
     [](nlohmann::json s) {
       s["candidates"][0] = {{"kind", "arkode"}, {"table", "DOPRI"}, {"rtols", {1e-6}}};
       return s;
     }},
    {"duplicate label", "/candidates/1:",
     [](nlohmann::json s) { s["candidates"][1] = s["candidates"][0]; return s; }},
    {"fixed-step reference", "/reference/kind:",
     [](nlohmann::json s) { s["reference"] = {{"kind", "rk4"}}; return s; }},
    {"fixed-step arkode reference", "/reference/step:",
     [](nlohmann::json s) { s["reference"] = {{"kind", "arkode"}, {"step", 1e-4}}; return s; }},
    {"reference atol", "/reference/atol:",
     [](nlohmann::json s) { s["reference"] = {{"kind", "cvode"}, {"atol", 0}}; return s; }},
    {"unknown mode", "/modes/1:",
     [](nlohmann::json s) { s["modes"][1] = "open"; return s; }},
    {"bad inline experiment", "/experiment/controller/period:",
     [](nlohmann::json s) { s["experiment"]["controller"]["period"] = -1; return s; }},
    {"missing experiment file", "/experiment:",
     [](nlohmann::json s) { s["experiment"] = "no_such_file.json"; return s; }},
};

TEST_F(AccuracyCli, InvalidStudiesExitTwoWithThePointerAndWriteNothing) {
  for (const BadCase& c : kBadCases) {
    const fs::path study = write("study.json", c.edit(valid_study()));
    const fs::path out = dir_ / "out";
    EXPECT_EQ(sgfpt("accuracy '" + study.string() + "' --out '" + out.string() + "'"), 2) << c.what;
    EXPECT_NE(err_.find(std::string("error: ") + c.pointer), std::string::npos)
        << c.what << ": stderr was\n" << err_;
    EXPECT_FALSE(fs::exists(out)) << c.what;
  }
}

TEST_F(AccuracyCli, ShortStudyEndToEnd) {
  const fs::path study = write("study.json", valid_study());
  const fs::path out = dir_ / "out";
  ASSERT_EQ(sgfpt("accuracy '" + study.string() + "' --out '" + out.string() + "'"), 0) << err_;
  EXPECT_NE(err_.find("[ 1/"), std::string::npos) << "progress on stderr";
  for (const char* f : {"accuracy.csv", "orders.csv", "failures.csv", "reference.json", "study.json"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;

  const auto rows = read_csv(out / "accuracy.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(read_text(out / "accuracy.csv").substr(0, read_text(out / "accuracy.csv").find('\n')),
            "integrator,setting,mode,error_max,error_rms,error_final,rhs_evaluations,steps,"
            "wall_time_s");
  EXPECT_EQ(rows.size(), 1u + (4 + 4 + 2 + 1) * 2);

  std::map<std::string, double> order;
  for (const auto& r : read_csv(out / "orders.csv"))
    if (r.size() == 3 && !r[2].empty() && r[0] != "integrator") order[r[0] + " " + r[1]] = std::stod(r[2]);
  EXPECT_NEAR(order.at("euler open_loop"), 1.0, 0.1);
  EXPECT_NEAR(order.at("rk4 open_loop"), 4.0, 0.3);
  EXPECT_NEAR(order.at("euler closed_loop"), 1.0, 0.1);

  // The starved CVODE (max_steps 1) fails: its rows have no errors, failures.csv says why.
  for (const auto& r : rows) {
    if (r[0] == "starved") {
      EXPECT_TRUE(r[3].empty() && r[4].empty() && r[5].empty());
    }
  }
  const auto failures = read_csv(out / "failures.csv");
  EXPECT_EQ(failures.size(), 3u);
  EXPECT_NE(read_text(out / "failures.csv").find("too_much_work"), std::string::npos);

  const auto ref = nlohmann::json::parse(read_text(out / "reference.json"));
  EXPECT_EQ(ref["integrator"]["rtol"], 1e-12);  // the default reference
  EXPECT_EQ(ref["integrator"]["method"], "adams");
  ASSERT_EQ(ref["self_convergence"].size(), 2u);
  for (const auto& sc : ref["self_convergence"]) EXPECT_LT(sc["max_difference"].get<double>(), 1e-10);
  EXPECT_TRUE(ref["self_convergence_ok"].get<bool>());
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::is_regular_file(out / "work_precision.png"));
  }

  // No --force: refused. The resolved study.json repeats the study (same rows but wall times).
  EXPECT_EQ(sgfpt("accuracy '" + study.string() + "' --out '" + out.string() + "' -q"), 2);
  const fs::path again = dir_ / "again";
  ASSERT_EQ(sgfpt("accuracy '" + (out / "study.json").string() + "' --out '" + again.string() +
                  "' --quiet"), 0) << err_;
  const auto rows2 = read_csv(again / "accuracy.csv");
  ASSERT_EQ(rows2.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j + 1 < rows[i].size(); ++j) EXPECT_EQ(rows2[i][j], rows[i][j]);
}

}  // namespace

// --no-timings: the same study twice gives the same bytes in every file (no wall time anywhere;
// reference.json without its provenance), and the work-precision figure is still drawn from the
// rhs counts.
TEST_F(AccuracyCli, NoTimingsMakesTheStudyFilesReproducible) {
  const fs::path study = write("study.json", valid_study());
  for (const char* out : {"a", "b"})
    ASSERT_EQ(sgfpt("accuracy '" + study.string() + "' --out '" + (dir_ / out).string() + "' --quiet --no-timings"), 0) << err_;
  for (const char* f : {"accuracy.csv", "orders.csv", "work_precision.dat", "work_precision.gp"})
    EXPECT_EQ(read_text(dir_ / "a" / f), read_text(dir_ / "b" / f)) << f;
  // reference.json with its "provenance" removed (start time and command line differ by design).
  auto without_provenance = [](nlohmann::json j) { return j.erase("provenance") == 1 ? j.dump(2) : std::string("no provenance"); };
  EXPECT_EQ(without_provenance(nlohmann::json::parse(read_text(dir_ / "a" / "reference.json"))),
            without_provenance(nlohmann::json::parse(read_text(dir_ / "b" / "reference.json"))));
  const auto rows = read_csv(dir_ / "a" / "accuracy.csv");
  ASSERT_GT(rows.size(), 1u);
  EXPECT_EQ(rows[0].back(), "wall_time_s");
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i].back(), "") << i;
  const auto reference = nlohmann::json::parse(read_text(dir_ / "a" / "reference.json"));
  EXPECT_TRUE(reference["study_wall_time_s"].is_null());
  EXPECT_TRUE(reference["cost"]["wall_time_s"].is_null());
  EXPECT_EQ(read_text(dir_ / "a" / "work_precision.gp").find("wall time"), std::string::npos);
}

// A figure that gnuplot fails to draw is a warning naming the study's own directory, where the
// script is, not the staging directory it was drawn in (gone once the study is in place).
TEST_F(AccuracyCli, AFigureWarningNamesTheFinalDirectory) {
  const fs::path study = write("study.json", valid_study());
  const fs::path out = dir_ / "acc";
  ASSERT_EQ(sgfpt("accuracy '" + study.string() + "' --out '" + out.string() + "' --quiet --gnuplot /bin/false"), 0) << err_;
  EXPECT_NE(err_.find("warning: the work-precision figure was not drawn"), std::string::npos) << err_;
  EXPECT_NE(err_.find((out / "work_precision.gp").string()), std::string::npos) << err_;
  EXPECT_EQ(err_.find(".tmp-"), std::string::npos) << err_;
  EXPECT_TRUE(fs::is_regular_file(out / "work_precision.gp"));
}
