// Bounded input (issue: data safety, item 6): every input file must be a regular file of at most
// 64 MiB, refused without reading (a FIFO must not block), and JSON nests at most 64 levels,
// refused while parsing. Library level and end to end through every command that reads input.
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_test_util.hpp"
#include "descriptor_cases.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/io/input_file.hpp>

namespace {

namespace fs = std::filesystem;
namespace io = sgfpt::io;
using nlohmann::json;

using cli_test::quoted;
using cli_test::Result;
using cli_test::slurp;

// The one issue of a DescriptorError thrown by f, or a failure.
template <class F>
io::Issue only_issue(F&& f) {
  try {
    f();
  } catch (const io::DescriptorError& e) {
    EXPECT_EQ(e.issues().size(), 1u) << e.what();
    return e.issues().front();
  }
  ADD_FAILURE() << "no DescriptorError";
  return {};
}

std::size_t tokens(const std::string& pointer) {
  return static_cast<std::size_t>(std::count(pointer.begin(), pointer.end(), '/'));
}

class InputFile : public cli_test::ScratchTest {
 protected:
  fs::path fifo(const std::string& name) const {
    const fs::path p = dir_ / name;
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
    return p;
  }
};

TEST_F(InputFile, ReadsARegularFileWhole) {
  const std::string text = "{\"a\": [1, 2, 3]}\n";
  EXPECT_EQ(io::read_input_file(write("a.json", text), "descriptor"), text);
  EXPECT_EQ(io::read_json_file(dir_ / "a.json", "descriptor"), json::parse(text));
}

TEST_F(InputFile, MissingFileNamesPathAndReason) {
  const io::Issue i = only_issue([&] { io::read_input_file(dir_ / "none.json", "descriptor"); });
  EXPECT_NE(i.message.find((dir_ / "none.json").string()), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("No such file"), std::string::npos) << i.message;
}

TEST_F(InputFile, FifoIsRefusedWithoutBlocking) {
  const fs::path p = fifo("pipe.json");
  auto result = std::async(std::launch::async, [&] {
    return only_issue([&] { io::read_input_file(p, "descriptor"); });
  });
  if (result.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_NONBLOCK);  // unblock the reader, then fail
    if (fd >= 0) ::close(fd);
    FAIL() << "read_input_file blocked on a FIFO";
  }
  const io::Issue i = result.get();
  EXPECT_EQ(i.pointer, "");
  EXPECT_NE(i.message.find(p.string()), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("FIFO"), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("expected a regular file of at most 64 MiB"), std::string::npos);
}

TEST_F(InputFile, DirectoryAndDevicesAreRefused) {
  for (const fs::path& p : {dir_, fs::path("/dev/zero"), fs::path("/dev/null")}) {
    const io::Issue i = only_issue([&] { io::read_input_file(p, "suite"); });
    EXPECT_NE(i.message.find("cannot read suite '" + p.string() + "'"), std::string::npos)
        << i.message;
    EXPECT_NE(i.message.find(p == dir_ ? "a directory" : "a character device"), std::string::npos)
        << i.message;
  }
}

TEST_F(InputFile, SixtyFourMiBIsTheLimit) {
  const fs::path p = write("big.json", "");
  fs::resize_file(p, io::kMaxInputBytes);  // sparse: cheap to make
  EXPECT_EQ(io::read_input_file(p, "descriptor").size(), io::kMaxInputBytes);
  fs::resize_file(p, io::kMaxInputBytes + 1);
  const io::Issue i = only_issue([&] { io::read_input_file(p, "descriptor"); });
  EXPECT_NE(i.message.find("it is " + std::to_string(io::kMaxInputBytes + 1) + " bytes"),
            std::string::npos) << i.message;
  EXPECT_NE(i.message.find(p.string()), std::string::npos) << i.message;
}

// Nesting depth: objects and arrays, 64 levels accepted, the 65th refused at its pointer.
std::string nested_arrays(std::size_t depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}
std::string nested_objects(std::size_t depth) {
  std::string s;
  for (std::size_t i = 0; i < depth; ++i) s += "{\"k/" + std::to_string(i) + "\": ";
  return s + "0" + std::string(depth, '}');
}

TEST(JsonDepth, SixtyFourLevelsAreAccepted) {
  EXPECT_NO_THROW(io::detail::parse_strict(nested_arrays(io::detail::kMaxJsonDepth)));
  EXPECT_NO_THROW(io::detail::parse_strict(nested_objects(io::detail::kMaxJsonDepth)));
}

TEST(JsonDepth, TheSixtyFifthLevelIsRefusedAtItsPointer) {
  const io::Issue a = only_issue([] { io::detail::parse_strict(nested_arrays(65)); });
  std::string expected;
  for (int i = 0; i < 64; ++i) expected += "/0";
  EXPECT_EQ(a.pointer, expected);
  EXPECT_NE(a.message.find("deeper than 64 levels"), std::string::npos) << a.message;
  const io::Issue o = only_issue([] { io::detail::parse_strict(nested_objects(65)); });
  expected.clear();
  for (int i = 0; i < 64; ++i) expected += "/k~1" + std::to_string(i);  // RFC 6901 escaped
  EXPECT_EQ(o.pointer, expected);
}

TEST(JsonDepth, AHundredThousandLevelsAreRefusedAtLevelSixtyFive) {
  // Used to take quadratic time and memory (one pointer string per level) and end in bad_alloc.
  std::string text;
  for (int i = 0; i < 100000; ++i) text += "{\"a\": [";
  const io::Issue i = only_issue([&] { io::detail::parse_strict(text); });
  EXPECT_EQ(tokens(i.pointer), 64u) << i.pointer.substr(0, 80);
  EXPECT_EQ(i.pointer.substr(0, 8), "/a/0/a/0");
}

TEST(JsonDepth, DuplicateKeysStillNameTheirPointerThroughArrays) {
  const io::Issue i = only_issue(
      [] { io::detail::parse_strict(R"({"a": [1, [2], {"b": 1, "b": 2}], "c": 0})"); });
  EXPECT_EQ(i.pointer, "/a/2/b");
  EXPECT_NE(i.message.find("duplicate key 'b'"), std::string::npos);
}

TEST_F(InputFile, DeepDescriptorAndSuiteExitTwoNamingThePointer) {
  std::string deep = R"({"name": "x", "description": )" + nested_arrays(70) + "}";
  const fs::path d = write("deep.json", deep);
  Result r = sgfpt("validate " + quoted(d));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  std::string pointer = "/description";
  for (int i = 0; i < 63; ++i) pointer += "/0";
  EXPECT_NE(r.err.find("error: " + pointer + ": " + d.string() + ": objects and arrays nested "
                       "deeper than 64 levels"), std::string::npos) << r.err;
  const fs::path s = write("deep.suite.json", deep);  // Suite::load: before ordered_json::parse
  r = sgfpt("suite " + quoted(s) + " --out " + quoted(dir_ / "out"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(pointer + ": "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// Every command that reads an input file, given a FIFO (or /dev/zero) in its place: exit 2,
// the path named, nothing written, no blocking.
TEST_F(InputFile, EveryCommandRefusesAFifoAndDevZero) {
  const fs::path pipe = fifo("in.json");
  const fs::path pipe_fll = fifo("in.fll");
  const json fuzzy = [&] {
    json j = sgfpt::descriptor_cases::base_descriptor();
    j["controller"]["model"]["fuzzy"]["sin"] = {{"file", pipe_fll.string()}};
    return j;
  }();
  const fs::path fuzzy_descriptor = write("fuzzy.json", fuzzy.dump());
  const fs::path suite = write("s.suite.json", R"({"name": "s", "experiments": [")" +
                                                   pipe.string() + R"("]})");
  const fs::path study = write("a.accuracy.json", R"({"name": "a", "experiment": ")" +
                                                      pipe.string() + R"(", "candidates": [)"
                                                      R"({"kind": "euler", "steps": [1e-4]}]})");
  const fs::path out = dir_ / "out";
  struct Case {
    std::string args, names, pointer;
  };
  const std::vector<Case> cases = {
      {"validate " + quoted(pipe), pipe.string(), "/"},
      {"run " + quoted(pipe) + " --out " + quoted(out), pipe.string(), "/"},
      {"validate /dev/zero", "/dev/zero", "/"},
      {"suite " + quoted(pipe) + " --out " + quoted(out), pipe.string(), "/"},
      {"suite " + quoted(suite) + " --out " + quoted(out), pipe.string(), "/experiments/0"},
      {"accuracy " + quoted(pipe) + " --out " + quoted(out), pipe.string(), "/"},
      {"accuracy " + quoted(study) + " --out " + quoted(out), pipe.string(), "/experiment"},
      {"plot --fixed-point " + quoted(pipe) + " --out " + quoted(out), pipe.string(), "/"},
      {"plot --fuzzy " + quoted(pipe) + " --out " + quoted(out), pipe.string(), "/"},
      {"fuzzy export " + quoted(pipe) + " --format fll --out " + quoted(out), pipe.string(), "/"},
      {"validate " + quoted(fuzzy_descriptor), pipe_fll.string(), "/controller/model/fuzzy/sin/file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const Result r = sgfpt(c.args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("error: " + c.pointer + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'" + c.names + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.names == "/dev/zero" ? "character device" : "FIFO"), std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
