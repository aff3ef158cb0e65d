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

#include "cli_test_util.hpp"

#include "descriptor_cases.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/resolved.hpp>

namespace {

namespace fs = std::filesystem;
namespace cases = sgfpt::descriptor_cases;
using nlohmann::json;

using cli_test::quoted;
using cli_test::Result;
using cli_test::slurp;

class Cli : public cli_test::ScratchTest {};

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
  EXPECT_EQ(printed, sgfpt::io::to_json(sgfpt::io::parse_descriptor(base)));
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
