// The command's start-up (docs/install.md, "Start-up"): `sgfpt` loads no MPI library whatever
// the build (sgfpt-mpi has them), and linked statically (SGFPT_STATIC_COMMAND) no shared library
// but glibc's; the subcommands, whose options are built only for the one on the command line,
// still all answer.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "cli_test_util.hpp"

namespace {

using cli_test::ScratchTest;
namespace fs = std::filesystem;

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
    // libnlopt: NLopt's C library (tune's optimizers), of which Debian ships no archive; it needs
    // only libm.
    EXPECT_TRUE(l == "libc.so.6" || l == "libm.so.6" || l.rfind("ld-linux", 0) == 0 || l == "libnlopt.so.0")
        << l << " (a shared library beside the static libstdc++)";
#endif
}

class StartupCli : public ScratchTest {};

TEST_F(StartupCli, HelpListsEverySubcommandAndEachParsesItsOwnOptions) {
  const cli_test::Result top = sgfpt("--help");
  ASSERT_EQ(top.status, 0) << top.err;
  for (const char* c : {"run", "validate", "schema", "suite", "tune", "compare", "accuracy", "plot", "report", "fuzzy"}) {
    EXPECT_NE(top.out.find(std::string("\n  ") + c), std::string::npos) << c << "\n" << top.out;
    // Without its required arguments each one answers with its own usage, exit 2 (schema has
    // none: it prints the reference).
    const cli_test::Result bare = sgfpt(c);
    if (std::string(c) == "schema") {  // braces: gtest's EXPECT_* is an if itself (-Wdangling-else)
      EXPECT_EQ(bare.status, 0) << bare.err;
    } else {
      EXPECT_EQ(bare.status, 2) << c << ": " << bare.err;
    }
    // Its own message: the one of its options (plot checks its arguments itself).
    const char* own = std::string(c) == "plot" ? "give exactly one of" : "required";
    if (std::string(c) != "schema") {
      EXPECT_NE(bare.err.find(own), std::string::npos) << c << ": " << bare.err;
    }
  }
  const cli_test::Result v = sgfpt("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("sgfpt ", 0), 0u) << v.out;
  // An option of another subcommand is not one of this one's.
  const cli_test::Result wrong = sgfpt("schema --jobs 2");
  EXPECT_EQ(wrong.status, 2) << wrong.out;
}

// `ENV EXE ARGS` in the shell (ENV: variable assignments), stderr captured.
cli_test::Result run_with(const std::string& env, const fs::path& exe, const std::string& args,
                          const fs::path& dir) {
  const std::string command = env + " timeout 60 " + cli_test::quoted(exe) + " " + args + " > /dev/null 2> " +
                              cli_test::quoted(dir / "err.txt") + " < /dev/null";
  const int raw = std::system(command.c_str());
  cli_test::Result r;
  if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  r.err = cli_test::slurp(dir / "err.txt");
  return r;
}

// Under a launcher's environment without an MPI scheduler: a copy of sgfpt whose sibling
// sgfpt-mpi is that copy itself (a link) must not exec itself round, several ranks must not all
// run the suite into DIR, and one rank runs it on threads.
TEST_F(StartupCli, WithoutASchedulerOneRankRunsTheSuiteAndSeveralAreRefused) {
  fs::copy_file(SGFPT_EXE, dir_ / "sgfpt");
  fs::create_symlink(dir_ / "sgfpt", dir_ / "sgfpt-mpi");
  const std::string suite = cli_test::quoted(fs::path(SGFPT_SOURCE_DIR) / "experiments" / "paper.suite.json");
  const cli_test::Result several =
      run_with("OMPI_COMM_WORLD_SIZE=2", dir_ / "sgfpt", "suite " + suite + " --out " + cli_test::quoted(dir_ / "a") + " -q", dir_);
  EXPECT_EQ(several.status, 2) << several.err;
  EXPECT_NE(several.err.find("no MPI scheduler"), std::string::npos) << several.err;
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  const cli_test::Result one =
      run_with("OMPI_COMM_WORLD_SIZE=1", dir_ / "sgfpt", "suite " + suite + " --out " + cli_test::quoted(dir_ / "b") + " -q", dir_);
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir_ / "b" / "summary.csv"));
}

}  // namespace
