// The bad-input corpus, grown with the fields added since the foundation (issue 8): every
// rejected descriptor of descriptor_cases_more.hpp at the parser and through `sgfpt run`, and
// every rejected suite at Suite::from_json and through `sgfpt suite`: exit status 2, the
// pointer named, nothing written.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_test_util.hpp"

#include "descriptor_cases_more.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/suite/suite.hpp>

namespace {

namespace fs = std::filesystem;
namespace cases = sgfpt::descriptor_cases;
namespace io = sgfpt::io;
namespace suite = sgfpt::suite;
using nlohmann::json;

// "pointer: message" lines of the issues, and whether one matches.
bool has_issue(const std::vector<io::Issue>& issues, const std::string& pointer,
               const std::string& message, std::string& all) {
  bool found = false;
  for (const io::Issue& i : issues) {
    all += io::to_string(i) + "\n";
    found = found || (i.pointer == pointer && i.message.find(message) != std::string::npos);
  }
  return found;
}

class Scratch : public cli_test::ScratchTest {
 protected:
  // Runs `sgfpt <args>`; returns the exit status (-1 if it did not exit), stderr in err.
  int sgfpt(const std::string& args, std::string& err) const {
    const cli_test::Result r = ScratchTest::sgfpt(args);
    err = r.err;
    return r.status;
  }
};

class MoreBadDescriptor : public Scratch, public ::testing::WithParamInterface<cases::BadCase> {};

TEST_P(MoreBadDescriptor, IsRejectedAtItsPointer) {
  const cases::BadCase& bad = GetParam();
  json j = cases::base_descriptor();
  bad.mutate(j);
  std::string all;
  try {
    (void)io::parse_descriptor(j, dir_);
    FAIL() << "accepted: " << j.dump();
  } catch (const io::DescriptorError& e) {
    EXPECT_TRUE(has_issue(e.issues(), bad.pointer, bad.message, all))
        << "expected an issue at " << bad.pointer << " containing \"" << bad.message << "\"; got:\n" << all;
  }
}

TEST_P(MoreBadDescriptor, CliExitsTwoNamingThePointerAndWritesNothing) {
  const cases::BadCase& bad = GetParam();
  json j = cases::base_descriptor();
  bad.mutate(j);
  const fs::path file = write("bad.json", j.dump(2)), out = dir_ / "out";
  std::string err;
  EXPECT_EQ(sgfpt("run '" + file.string() + "' --out '" + out.string() + "'", err), 2) << err;
  const std::string pointer = bad.pointer.empty() ? "/" : bad.pointer;
  EXPECT_NE(err.find("error: " + pointer + ": "), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Table, MoreBadDescriptor, ::testing::ValuesIn(cases::more_bad_cases()),
                         [](const auto& p) { return p.param.name; });

// No two cases of the two tables share a name (they are seeds and test names).
TEST(MoreBadDescriptorTable, NamesAreDistinctFromTheFoundationsTable) {
  std::set<std::string> names;
  for (const auto& c : cases::bad_cases()) names.insert(c.name);
  for (const auto& c : cases::more_bad_cases()) EXPECT_TRUE(names.insert(c.name).second) << c.name;
}

class BadSuite : public Scratch, public ::testing::WithParamInterface<cases::BadSuite> {};

TEST_P(BadSuite, IsRejectedAtItsPointer) {
  const cases::BadSuite& bad = GetParam();
  const std::string text = cases::suite_text(bad);
  std::string all;
  try {
    (void)suite::Suite::from_json(nlohmann::ordered_json::parse(text), dir_);
    FAIL() << "accepted: " << text;
  } catch (const io::DescriptorError& e) {
    EXPECT_TRUE(has_issue(e.issues(), bad.pointer, bad.message, all))
        << "expected an issue at " << bad.pointer << " containing \"" << bad.message << "\"; got:\n" << all;
  }
}

TEST_P(BadSuite, CliExitsTwoNamingThePointerAndWritesNothing) {
  const cases::BadSuite& bad = GetParam();
  const fs::path file = write("bad.suite.json", cases::suite_text(bad)), out = dir_ / "out";
  std::string err;
  EXPECT_EQ(sgfpt("suite '" + file.string() + "' --out '" + out.string() + "' -j 1", err), 2) << err;
  const std::string pointer = bad.pointer.empty() ? "/" : bad.pointer;
  EXPECT_NE(err.find("error: " + pointer + ": "), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Table, BadSuite, ::testing::ValuesIn(cases::bad_suites()),
                         [](const auto& p) { return p.param.name; });

TEST(BadSuiteText, InvalidJsonAndDuplicateKeysAreDescriptorErrors) {
  const fs::path dir = fs::temp_directory_path() / ("sgfpt_more_json_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const std::string text : {R"({"name": "s", )", R"({"name": "s", "name": "t"})"}) {
    std::ofstream(dir / "s.suite.json", std::ios::binary) << text;
    EXPECT_THROW((void)suite::Suite::load(dir / "s.suite.json"), io::DescriptorError) << text;
  }
  fs::remove_all(dir);
}

}  // namespace
