// End-to-end: the sgfpt CLI rejects bad descriptors with exit status 2, names the JSON pointer on
// stderr and writes nothing; `sgfpt validate` prints the resolved descriptor.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "descriptor_cases.hpp"
#include "experiment/descriptor.hpp"
#include "experiment/resolved.hpp"

namespace {

namespace fs = std::filesystem;
namespace cases = sgfpt::descriptor_cases;
using nlohmann::json;

struct Result {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string out, err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Single-quoted for the shell (built by appending: GCC 12 -O3 warns falsely on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string out(1, '\'');
  out += p.string();
  out += '\'';
  return out;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    dir_ = fs::temp_directory_path() /
           ("sgfpt_cli_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  Result sgfpt(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + SGFPT_EXE + "' " + args + " > " +
                                quoted(out) + " 2> " + quoted(err);
    const int raw = std::system(command.c_str());
    Result r;
    if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  fs::path dir_;
};

class CliBadDescriptor : public Cli, public ::testing::WithParamInterface<cases::BadCase> {};

TEST_P(CliBadDescriptor, ExitsWithStatus2NamingThePointerAndWritesNothing) {
  const cases::BadCase& bad = GetParam();
  json j = cases::base_descriptor();
  bad.mutate(j);
  const fs::path file = write("BAD.json", j.dump(2));
  const fs::path out = dir_ / "out";
  const Result r = sgfpt("run " + quoted(file) + " --out " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(bad.pointer), std::string::npos)
      << "stderr does not name " << bad.pointer << ":\n" << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "the run wrote " << out;
}

INSTANTIATE_TEST_SUITE_P(Table, CliBadDescriptor, ::testing::ValuesIn(cases::bad_cases()),
                         [](const auto& p) { return p.param.name; });

TEST_F(Cli, ValidatePrintsTheResolvedDescriptor) {
  const json base = cases::minimal_descriptor();
  const Result r = sgfpt("validate " + quoted(write("good.json", base.dump())));
  ASSERT_EQ(r.status, 0) << r.err;
  const json printed = json::parse(r.out);
  EXPECT_EQ(printed, sgfpt::experiment::to_json(sgfpt::experiment::parse_descriptor(base)));
  EXPECT_EQ(printed["controller"]["period"], 1e-3);  // defaults filled in
}

TEST_F(Cli, ValidateRejectsABadDescriptor) {
  json j = cases::base_descriptor();
  cases::set_at(j, "/controller/adaptation/lamda", 1);
  const Result r = sgfpt("validate " + quoted(write("bad.json", j.dump())));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/controller/adaptation/lamda"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty() || r.out.find('{') == std::string::npos) << r.out;
}

TEST_F(Cli, SyntaxErrorExitsWith2AndNamesTheFile) {
  const fs::path file = write("broken.json", "{\"name\": \"x\",\n \"duration\": }\n");
  const fs::path out = dir_ / "out";
  const Result r = sgfpt("run " + quoted(file) + " --out " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
