// The command's start-up (docs/install.md, "Start-up"): `sgfpt` loads no MPI library whatever
// the build (sgfpt-mpi has them), and linked statically (SGFPT_STATIC_COMMAND) no shared library
// but glibc's; the subcommands, whose options are built only for the one on the command line,
// still all answer.
#include <cstdio>
#include <set>
#include <string>

#include "cli_test_util.hpp"

namespace {

using cli_test::ScratchTest;

// The DT_NEEDED entries of an ELF file, as readelf prints them.
std::set<std::string> needed_libraries(const std::string& file) {
  std::set<std::string> libs;
  FILE* p = ::popen(("readelf -d '" + file + "'").c_str(), "r");
  if (!p) return libs;
  char line[512];
  while (std::fgets(line, sizeof line, p)) {
    const std::string l = line;
    const auto open = l.find("Shared library: ["), close = l.rfind(']');
    if (open != std::string::npos && close != std::string::npos)
      libs.insert(l.substr(open + 17, close - open - 17));
  }
  EXPECT_EQ(::pclose(p), 0) << "readelf -d " << file;
  return libs;
}

TEST(Startup, TheCommandLoadsNoMpiLibrary) {
  const std::set<std::string> libs = needed_libraries(SGFPT_EXE);
  ASSERT_FALSE(libs.empty());
  for (const std::string& l : libs)
    for (const char* mpi : {"libmpi", "libopen-", "libhwloc", "libevent", "libpmix"})
      EXPECT_NE(l.rfind(mpi, 0), 0u) << l;
}

TEST(Startup, TheStaticCommandNeedsOnlyGlibc) {
#ifndef SGFPT_STATIC_COMMAND
  GTEST_SKIP() << "built with SGFPT_STATIC_COMMAND=OFF";
#else
  for (const std::string& l : needed_libraries(SGFPT_EXE))
    EXPECT_TRUE(l == "libc.so.6" || l == "libm.so.6" || l.rfind("ld-linux", 0) == 0) << l << " (a shared library beside the static libstdc++)";
#endif
}

class StartupCli : public ScratchTest {};

TEST_F(StartupCli, HelpListsEverySubcommandAndEachParsesItsOwnOptions) {
  const cli_test::Result top = sgfpt("--help");
  ASSERT_EQ(top.status, 0) << top.err;
  for (const char* c : {"run", "validate", "schema", "suite", "compare", "accuracy", "plot", "report", "fuzzy"}) {
    EXPECT_NE(top.out.find(std::string("\n  ") + c), std::string::npos) << c << "\n" << top.out;
    // Without its required arguments each one answers with its own usage, exit 2 (schema has
    // none: it prints the reference).
    const cli_test::Result bare = sgfpt(c);
    if (std::string(c) == "schema") EXPECT_EQ(bare.status, 0) << bare.err;
    else EXPECT_EQ(bare.status, 2) << c << ": " << bare.err;
    // Its own message: the one of its options (plot checks its arguments itself).
    const char* own = std::string(c) == "plot" ? "give exactly one of" : "required";
    if (std::string(c) != "schema") EXPECT_NE(bare.err.find(own), std::string::npos) << c << ": " << bare.err;
  }
  const cli_test::Result v = sgfpt("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("sgfpt ", 0), 0u) << v.out;
  // An option of another subcommand is not one of this one's.
  const cli_test::Result wrong = sgfpt("schema --jobs 2");
  EXPECT_EQ(wrong.status, 2) << wrong.out;
}

}  // namespace
