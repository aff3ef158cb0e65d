// What sgfpt may remove or overwrite is what its manifests record (docs/cli.md, "Output
// directories and --force"): the reproductions of issue 33's data-loss and resume cases (a user's
// files inside a run, a suite, a report's directory; a foreign run kept by --resume), and the
// manifest's own rules, each in a temporary directory of its own.
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <linux/fs.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = sgfpt::io;
using suite_test::read_text;
using suite_test::write_text;

std::set<std::string> lines_of(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.insert(l);
  return out;
}

bool contains(const std::string& haystack, const std::string& needle) { return haystack.find(needle) != std::string::npos; }

class Ownership : public ::testing::Test {
 protected:
  Ownership() : t_(std::string("own_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()) {
    write_text(t_ / "e.json", suite_test::quick_base(0.05, 10));
    write_text(t_ / "s.suite.json", R"({"name": "s", "grid": {"name": "g", "base": )" + suite_test::quick_base(0.05, 10) +
                                        R"(, "parameters": {"/kinematics/lambda": [2, 3, 4]}}})");
  }
  fs::path dir() const { return t_.path; }
  suite_test::Result run(const std::string& out, const std::string& extra = "") const {
    return suite_test::sgfpt_in(dir(), "run e.json --out " + out + " -q " + extra);
  }
  suite_test::Result suite(const std::string& out, const std::string& extra = "") const {
    return suite_test::sgfpt_in(dir(), "suite s.suite.json --out " + out + " -q -j 1 " + extra);
  }
  suite_test::TempDir t_;
};

}  // namespace

// C1: a forced run kept nothing the user had put into the old run directory.
TEST_F(Ownership, ForcedRunRefusesADirectoryWithTheUsersFilesAndKeepsThem) {
  ASSERT_EQ(run("c1").code, 0);
  const std::string summary = read_text(dir() / "c1" / "summary.json");
  write_text(dir() / "c1" / "notes.txt", "notes\n");
  fs::create_directory(dir() / "c1" / "mine");
  const auto r = run("c1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "c1/notes.txt")) << r.err;
  EXPECT_TRUE(contains(r.err, "c1/mine")) << r.err;
  EXPECT_TRUE(contains(r.err, "sgfpt did not write")) << r.err;
  EXPECT_EQ(read_text(dir() / "c1" / "notes.txt"), "notes\n");
  EXPECT_TRUE(fs::is_directory(dir() / "c1" / "mine"));
  EXPECT_EQ(read_text(dir() / "c1" / "summary.json"), summary);  // the old run, untouched
  // Moved out, the directory is sgfpt's alone again and is replaced.
  fs::remove(dir() / "c1" / "notes.txt");
  fs::remove(dir() / "c1" / "mine");
  EXPECT_EQ(run("c1", "--force").code, 0);
}

// The refusal lists at most ten paths.
TEST_F(Ownership, TheRefusalListsAtMostTenPaths) {
  ASSERT_EQ(run("c1").code, 0);
  for (int i = 0; i < 25; ++i) write_text(dir() / "c1" / ("f" + std::to_string(i)), "x");
  const auto r = run("c1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  std::size_t listed = 0;
  for (std::size_t at = 0; (at = r.err.find("c1/f", at)) != std::string::npos; ++at) ++listed;
  EXPECT_EQ(listed, 10u) << r.err;
  EXPECT_TRUE(contains(r.err, "…")) << r.err;
}

// C1 for suites: a user's analysis.txt and notebooks/ (with a file) inside the suite directory.
TEST_F(Ownership, ForcedSuiteRefusesTheUsersFilesAtEveryDepth) {
  ASSERT_EQ(suite("s1").code, 0);
  write_text(dir() / "s1" / "analysis.txt", "a");
  fs::create_directories(dir() / "s1" / "notebooks");
  write_text(dir() / "s1" / "notebooks" / "n.ipynb", "{}");
  auto r = suite("s1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "s1/analysis.txt") && contains(r.err, "s1/notebooks")) << r.err;
  EXPECT_EQ(read_text(dir() / "s1" / "notebooks" / "n.ipynb"), "{}");
  // A file inside one of the suite's runs, and one inside its inputs/ copy.
  fs::remove(dir() / "s1" / "analysis.txt");
  fs::remove_all(dir() / "s1" / "notebooks");  // the test's own
  write_text(dir() / "s1" / "g-0001" / "mine.txt", "m");
  write_text(dir() / "s1" / "inputs" / "extra.json", "{}");
  r = suite("s1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "g-0001/mine.txt") && contains(r.err, "inputs/extra.json")) << r.err;
  EXPECT_EQ(read_text(dir() / "s1" / "g-0001" / "mine.txt"), "m");
  // --resume and report refuse it too.
  r = suite("s1", "--resume");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "g-0001/mine.txt")) << r.err;
  r = suite_test::sgfpt_in(dir(), "report s1 -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "s1" / "report.md"));
}

// C1 for --resume: a marked run directory without summary.json is replaced by a resume, but
// not when the user put a file into it.
TEST_F(Ownership, ResumeDoesNotReplaceAnIncompleteRunHoldingTheUsersFile) {
  ASSERT_EQ(suite("s1").code, 0);
  fs::remove(dir() / "s1" / "g-0001" / "summary.json");  // as a killed run leaves it: incomplete
  write_text(dir() / "s1" / "g-0001" / "mine.txt", "m");
  auto r = suite("s1", "--resume");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "g-0001/mine.txt")) << r.err;
  EXPECT_EQ(read_text(dir() / "s1" / "g-0001" / "mine.txt"), "m");
  fs::remove(dir() / "s1" / "g-0001" / "mine.txt");
  r = suite("s1", "--resume");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "s1" / "g-0001" / "summary.json"));
}

// M1: a run put in place of one of the suite's runs is not the suite's; --resume names it and
// writes nothing (summary.csv is not rebuilt with its metrics).
TEST_F(Ownership, ResumeRefusesAForeignRunInPlaceOfTheSuitesOwn) {
  ASSERT_EQ(suite("s1").code, 0);
  const std::string csv = read_text(dir() / "s1" / "summary.csv");
  nlohmann::json other = nlohmann::json::parse(suite_test::quick_base(0.07, 10));
  write_text(dir() / "other.json", other.dump());
  // sgfpt itself writes no run into a suite's directory (below); a user moves one in.
  auto r = suite_test::sgfpt_in(dir(), "run other.json --out s1/g-0001 --force -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "inside the sgfpt suite directory")) << r.err;
  ASSERT_EQ(suite_test::sgfpt_in(dir(), "run other.json --out other -q").code, 0);
  fs::remove_all(dir() / "s1" / "g-0001");  // the test's own
  fs::rename(dir() / "other", dir() / "s1" / "g-0001");
  r = suite("s1", "--resume");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "g-0001")) << r.err;
  EXPECT_TRUE(contains(r.err, "experiment.json")) << r.err;
  EXPECT_EQ(read_text(dir() / "s1" / "summary.csv"), csv);
}

// The minor case: a foreign directory in place of a later run is refused before any missing
// run is written.
TEST_F(Ownership, ResumeChecksEveryRunBeforeRunningAny) {
  ASSERT_EQ(suite("s1").code, 0);
  // Two runs gone (the test's own removal), an unmarked directory at the second's id.
  fs::remove_all(dir() / "s1" / "g-0000");
  fs::remove_all(dir() / "s1" / "g-0002");
  fs::create_directory(dir() / "s1" / "g-0002");
  auto r = suite("s1", "--resume");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "g-0002")) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "s1" / "g-0000"));  // nothing ran
}

// A report.md the user wrote is never overwritten; report refuses its directory.
TEST_F(Ownership, ReportNeverOverwritesAReportTheUserWrote) {
  ASSERT_EQ(run("c1").code, 0);
  write_text(dir() / "c1" / "report.md", "my own report\n");
  const auto r = suite_test::sgfpt_in(dir(), "report c1 -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "c1/report.md")) << r.err;
  EXPECT_EQ(read_text(dir() / "c1" / "report.md"), "my own report\n");
  EXPECT_FALSE(fs::exists(dir() / "c1" / "report.html"));
}

// sgfpt's own report, figures and their rewrites are recorded, so the run stays replaceable.
TEST_F(Ownership, WhatPlotAndReportWriteIsRecordedAndReplaced) {
  ASSERT_EQ(run("c1").code, 0);
  ASSERT_EQ(suite_test::sgfpt_in(dir(), "report c1 -q").code, 0) << "report";
  ASSERT_EQ(suite_test::sgfpt_in(dir(), "report c1 -q").code, 0) << "a second report";
  const auto m = io::read_manifest(dir() / "c1");
  for (const char* f : {"experiment.json", "series.csv", "summary.json", "report.md", "report.html"})
    EXPECT_EQ(m.count(f), 1u) << f;
  EXPECT_TRUE(io::foreign_entries(dir() / "c1").empty());
  EXPECT_EQ(run("c1", "--force").code, 0);
  EXPECT_FALSE(fs::exists(dir() / "c1" / "report.md"));
  EXPECT_EQ(io::read_manifest(dir() / "c1"), (std::unordered_set<std::string>{"experiment.json", "series.csv", "summary.json"}));
}

// A suite's manifest records its own files, inputs/ and its runs; each run has its own.
TEST_F(Ownership, ASuitesManifestRecordsItsFilesAndRuns) {
  ASSERT_EQ(suite("s1").code, 0);
  const auto m = io::read_manifest(dir() / "s1");
  for (const char* f : {"suite.json", "inputs/", "inputs/manifest.json", "inputs/s.suite.json", "g-0000/", "g-0001/",
                        "g-0002/", "summary.csv", "stats.csv", "stats.provenance.json"})
    EXPECT_EQ(m.count(f), 1u) << f;
  EXPECT_EQ(io::read_manifest(dir() / "s1" / "g-0000").count("summary.json"), 1u);
  EXPECT_TRUE(io::foreign_entries(dir() / "s1").empty());
  EXPECT_EQ(suite("s1", "--force").code, 0);
}

// A directory of an sgfpt from before manifests: nothing in it is known to be sgfpt's.
TEST_F(Ownership, ADirectoryWithoutAManifestIsNotReplaced) {
  ASSERT_EQ(run("c1").code, 0);
  fs::remove(dir() / "c1" / io::kManifestName);
  const auto r = run("c1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "did not record its files")) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "c1" / "summary.json"));
}

// A link where sgfpt wrote a file is not sgfpt's (and is never followed).
TEST_F(Ownership, ALinkInPlaceOfARecordedFileIsForeign) {
  ASSERT_EQ(run("c1").code, 0);
  write_text(dir() / "precious", "p");
  fs::remove(dir() / "c1" / "series.csv");
  fs::create_symlink(dir() / "precious", dir() / "c1" / "series.csv");
  const auto r = run("c1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "c1/series.csv")) << r.err;
  EXPECT_EQ(read_text(dir() / "precious"), "p");
}

// plot writes into a run directory only names that are free or its own.
TEST_F(Ownership, PlotNeverOverwritesAFigureTheUserPutThere) {
  ASSERT_EQ(run("c1").code, 0);
  ASSERT_EQ(suite_test::sgfpt_in(dir(), "plot c1 -q").code, 0);
  // Which figures plot writes: the PNGs it recorded.
  std::string png;
  for (const std::string& e : io::read_manifest(dir() / "c1"))
    if (e.ends_with(".png")) png = e;
  ASSERT_FALSE(png.empty());
  ASSERT_EQ(run("c2").code, 0);
  write_text(dir() / "c2" / png, "my figure");
  const auto r = suite_test::sgfpt_in(dir(), "plot c2 -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "sgfpt did not write")) << r.err;
  EXPECT_EQ(read_text(dir() / "c2" / png), "my figure");
}

// The manifest's rules, on the library's functions.
TEST_F(Ownership, ClaimRecordsBeforeWritingAndRefusesOthersFiles) {
  const fs::path d = dir() / "own";
  fs::create_directory(d);
  io::write_marker(d, io::OutputKind::plot);
  io::write_file_atomically(d / "a.dat", "1");
  EXPECT_EQ(io::read_manifest(d).count("a.dat"), 1u);
  io::write_file_atomically(d / "a.dat", "2");  // its own: rewritten, recorded once
  EXPECT_EQ(read_text(d / "a.dat"), "2");
  EXPECT_EQ(lines_of(read_text(d / io::kManifestName)), (std::set<std::string>{"\"a.dat\""}));
  write_text(d / "b.dat", "user");
  EXPECT_THROW(io::write_file_atomically(d / "b.dat", "x"), io::OutputRefused);
  EXPECT_EQ(read_text(d / "b.dat"), "user");
  // Below an unrecorded directory nothing is sgfpt's.
  fs::create_directory(d / "sub");
  EXPECT_FALSE(io::owner_of(d / "sub" / "c.dat").has_value());
  io::create_owned_directories(d / "data" / "deep");
  ASSERT_TRUE(io::owner_of(d / "data" / "deep" / "c.dat").has_value());
  EXPECT_EQ(io::owner_of(d / "data" / "deep" / "c.dat")->rel, "data/deep/c.dat");
  io::write_file_atomically(d / "data" / "deep" / "c.dat", "c");
  // What is found: the user's b.dat and sub/, not sgfpt's files nor its temporaries.
  pid_t gone = ::fork();  // a killed writer's pid
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  write_text(d / (".a.dat.tmp-" + std::to_string(gone) + "-0123abcd"), "partial");  // sgfpt's pattern exactly
  write_text(d / (".a.dat.tmp-" + std::to_string(gone) + "-abc"), "mine");  // only looks like one
  const auto found = io::foreign_entries(d);
  EXPECT_EQ(std::set<std::string>(found.begin(), found.end()),
            (std::set<std::string>{(d / "b.dat").string(), (d / "sub").string(),
                                   (d / (".a.dat.tmp-" + std::to_string(gone) + "-abc")).string()}));
  // Removal takes what is recorded and leaves the rest (and so the directory).
  const io::Removal r = io::remove_recorded(d);
  EXPECT_FALSE(r.complete());
  EXPECT_TRUE(fs::exists(d / "b.dat") && fs::exists(d / "sub"));
  EXPECT_FALSE(fs::exists(d / (".a.dat.tmp-" + std::to_string(gone) + "-0123abcd")));
  EXPECT_EQ(read_text(d / (".a.dat.tmp-" + std::to_string(gone) + "-abc")), "mine");
  EXPECT_FALSE(fs::exists(d / "a.dat") || fs::exists(d / "data"));
  // A file's name with a newline, and a line cut short by a kill, read back as they should.
  const fs::path e = dir() / "own2";
  fs::create_directory(e);
  io::write_marker(e, io::OutputKind::plot);
  io::record_in_manifest(e, "x\ny");
  std::ofstream(e / io::kManifestName, std::ios::app) << "\"cut";
  EXPECT_EQ(io::read_manifest(e), (std::unordered_set<std::string>{"x\ny"}));
}

// A file that appears in the old result after --force checked it (a race) is kept, under a
// visible name, and the replacement says so (exit 1) with the new result in place.
TEST_F(Ownership, AFileThatAppearsDuringAReplacementIsKept) {
  const fs::path out = dir() / "r";
  {
    io::StagedDirectory s(out, io::OutputKind::run, false);
    io::write_file_atomically(s.path() / "summary.json", "old");
    s.commit();
  }
  io::StagedDirectory s(out, io::OutputKind::run, true);
  io::write_file_atomically(s.path() / "summary.json", "new");
  write_text(out / "late.txt", "late");  // after the check, before the swap
  try {
    s.commit();
    ADD_FAILURE() << "commit did not report the kept file";
  } catch (const io::IoError& e) {
    EXPECT_TRUE(contains(e.what(), "late.txt")) << e.what();
  }
  EXPECT_EQ(read_text(out / "summary.json"), "new");
  bool kept = false;
  for (const auto& e : fs::directory_iterator(dir()))
    if (e.path().filename().string().starts_with("r.kept-")) {
      kept = true;
      EXPECT_EQ(read_text(e.path() / "late.txt"), "late");
      EXPECT_FALSE(fs::exists(e.path() / "summary.json"));  // sgfpt's old file went
    }
  EXPECT_TRUE(kept);
}

// The minor case: an old tree that cannot be removed (an immutable file) is reported, exit 1,
// and left under a visible name, not as a hidden temporary forever.
TEST_F(Ownership, AnOldRunThatCannotBeRemovedIsReported) {
  ASSERT_EQ(run("c1").code, 0);
  const fs::path f = dir() / "c1" / "summary.json";
  const int fd = ::open(f.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  int flags = 0;
  const bool immutable = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0 &&
                         (flags |= FS_IMMUTABLE_FL, ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0);
  if (!immutable) {
    ::close(fd);
    GTEST_SKIP() << "cannot make a file immutable here (needs root and a file system with the flag)";
  }
  const auto r = run("c1", "--force");
  flags &= ~FS_IMMUTABLE_FL;
  ::ioctl(fd, FS_IOC_SETFLAGS, &flags);
  ::close(fd);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "could not all be removed")) << r.err;
  bool kept = false, hidden = false;
  for (const auto& e : fs::directory_iterator(dir())) {
    const std::string name = e.path().filename().string();
    kept = kept || name.starts_with("c1.kept-");
    hidden = hidden || io::is_temporary_name(name);
  }
  EXPECT_TRUE(kept);
  EXPECT_FALSE(hidden);
  EXPECT_TRUE(fs::exists(dir() / "c1" / "summary.json"));  // the new result
}

// A kept run is the suite's only if all of it is: its experiment.json (even one that is not JSON
// at all), its summary.json (another run's copied in, or not an object) and its series file.
TEST_F(Ownership, ResumeRefusesAKeptRunWhoseFilesAreNotItsOwn) {
  ASSERT_EQ(suite("s1").code, 0);
  const std::string exp = read_text(dir() / "s1" / "g-0000" / "experiment.json");
  const std::string sum = read_text(dir() / "s1" / "g-0000" / "summary.json");
  struct Damage {
    const char* what;
    std::function<void()> make;
    const char* said;
  };
  const fs::path run = dir() / "s1" / "g-0000";
  const std::vector<Damage> cases = {
      {"experiment.json not JSON", [&] { write_text(run / "experiment.json", "x"); }, "experiment.json"},
      {"experiment.json cut short", [&] { write_text(run / "experiment.json", "{\"a\":"); }, "experiment.json"},
      {"another run's summary", [&] { fs::copy_file(dir() / "s1" / "g-0001" / "summary.json", run / "summary.json",
                                                    fs::copy_options::overwrite_existing); }, "summary.json"},
      {"summary.json an array", [&] { write_text(run / "summary.json", "[]"); }, "summary.json"},
      {"series.csv gone", [&] { fs::remove(run / "series.csv"); }, "series.csv"}};
  const std::string csv = read_text(dir() / "s1" / "summary.csv");
  for (const Damage& d : cases) {
    SCOPED_TRACE(d.what);
    d.make();
    const auto r = suite("s1", "--resume");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "g-0000") && contains(r.err, d.said)) << r.err;
    EXPECT_EQ(read_text(dir() / "s1" / "summary.csv"), csv);  // nothing written
    write_text(run / "experiment.json", exp);
    write_text(run / "summary.json", sum);
    if (!fs::exists(run / "series.csv")) {  // put back by sgfpt: the run removed, resumed
      fs::remove_all(run);
      ASSERT_EQ(suite("s1", "--resume").code, 0);
    }
  }
}

// No other command writes into a suite's directory: a run, a study, a plot directory there would
// stand for one of the suite's runs (or be taken for the user's).
TEST_F(Ownership, NothingButTheSuiteWritesIntoItsDirectory) {
  ASSERT_EQ(suite("s1").code, 0);
  for (const std::string& args : {std::string("run e.json --out s1/new -q"), std::string("run e.json --out s1/g-0000 --force -q"),
                                  std::string("plot --fixed-point '{\"kind\": \"tanh_generated\", \"K\": 0.5, \"D\": 0.6}' --out s1/fp -q"),
                                  std::string("suite s.suite.json --out s1/inner -q"),
                                  // deeper: inside a run of the suite, inside its inputs/
                                  std::string("run e.json --out s1/g-0000/x -q"), std::string("run e.json --out s1/inputs/sub/x -q"),
                                  std::string("plot --fixed-point '{\"kind\": \"tanh_generated\", \"K\": 0.5, \"D\": 0.6}' --out s1/g-0001/fp -q"),
                                  std::string("compare s1 --baseline g --out s1/inputs/c.csv -q"),
                                  std::string("compare s1 --baseline g --out s1/g-0000/c.csv -q")}) {
    SCOPED_TRACE(args);
    const auto r = suite_test::sgfpt_in(dir(), args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "inside the sgfpt suite directory")) << r.err;
  }
  EXPECT_TRUE(io::foreign_entries(dir() / "s1").empty());
}

// Files of the user that look like sgfpt's temporaries are the user's: only the names a
// manifest records exactly are sgfpt's.
TEST_F(Ownership, FilesNamedLikeTemporariesAreNotTakenForSgfpts) {
  ASSERT_EQ(run("t1").code, 0);
  for (const char* name : {".series.csv.tmp-1-a", ".summary.json.old-12-ff", "..sgfpt-output.json.tmp-1-c"})
    write_text(dir() / "t1" / name, "precious");
  auto r = run("t1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  for (const char* name : {".series.csv.tmp-1-a", ".summary.json.old-12-ff", "..sgfpt-output.json.tmp-1-c"})
    EXPECT_EQ(read_text(dir() / "t1" / name), "precious") << name;
  // In a suite: a file and an empty directory named like the suite's temporaries.
  ASSERT_EQ(suite("s1").code, 0);
  write_text(dir() / "s1" / ".summary.csv.tmp-1-a", "precious");
  fs::create_directory(dir() / "s1" / ".g-0002.tmp-4-d");
  r = suite("s1", "--resume");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(read_text(dir() / "s1" / ".summary.csv.tmp-1-a"), "precious");
  EXPECT_TRUE(fs::is_directory(dir() / "s1" / ".g-0002.tmp-4-d"));
}

// The refusal's list of paths is one path a line (it was printed as one line with \x0a).
TEST_F(Ownership, TheListOfPathsIsOneALine) {
  ASSERT_EQ(run("c1").code, 0);
  write_text(dir() / "c1" / "a.txt", "a");
  write_text(dir() / "c1" / "b\x1b[2J.txt", "b");  // a hostile name stays on its line, escaped
  const auto r = run("c1", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "\n  " + (dir() / "c1" / "a.txt").string() + "\n") ||
              contains(r.err, "\n  " + (dir() / "c1" / "a.txt").string()))
      << r.err;
  EXPECT_FALSE(contains(r.err, "\\x0a")) << r.err;
  EXPECT_TRUE(contains(r.err, "b\\x1b[2J.txt")) << r.err;
  EXPECT_FALSE(contains(r.err, "\x1b")) << r.err;
}

// A manifest that is a FIFO or a hard link to a user's file is not sgfpt's: nothing waits on it,
// nothing is appended to the user's file.
TEST_F(Ownership, AManifestThatIsAFifoOrAHardLinkIsRefusedAtOnce) {
  ASSERT_EQ(run("r").code, 0);
  fs::remove(dir() / "r" / io::kManifestName);
  ASSERT_EQ(::mkfifo((dir() / "r" / io::kManifestName).c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  auto r = suite_test::sgfpt_in(dir(), "plot r -q");  // under `timeout` in ctest: a hang would fail it
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  ASSERT_EQ(run("h").code, 0);
  write_text(dir() / "mine.txt", "mine\n");
  fs::remove(dir() / "h" / io::kManifestName);
  fs::create_hard_link(dir() / "mine.txt", dir() / "h" / io::kManifestName);
  r = suite_test::sgfpt_in(dir(), "plot h -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(read_text(dir() / "mine.txt"), "mine\n");
}

// A user's file in the staging directory a killed sgfpt left beside the output: the next run
// removes sgfpt's files there and brings the rest out of hiding, saying so.
TEST_F(Ownership, AUsersFileInAKilledStagingDirectoryIsBroughtOutOfHiding) {
  ASSERT_EQ(run("c1").code, 0);
  pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const fs::path left = dir() / (".c1.tmp-" + std::to_string(gone) + "-0123abcd");
  fs::create_directory(left);
  io::write_marker(left, io::OutputKind::run);
  io::record_in_manifest(left, "series.csv");
  write_text(left / "series.csv", "partial");
  write_text(left / "mine.txt", "mine");
  const auto r = run("c1", "--force");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "warning:") && contains(r.err, "sgfpt did not write")) << r.err;
  bool found = false;
  for (const auto& e : fs::directory_iterator(dir()))
    if (e.path().filename().string().starts_with("c1.kept-")) {
      found = true;
      EXPECT_EQ(read_text(e.path() / "mine.txt"), "mine");
      EXPECT_FALSE(fs::exists(e.path() / "series.csv"));
    }
  EXPECT_TRUE(found);
  EXPECT_FALSE(fs::exists(left));
}

TEST(TemporaryOf, OnlySgfptsExactPatternNamesATemporary) {
  EXPECT_EQ(io::temporary_of(".summary.csv.tmp-123-0a1b2c3d"), "summary.csv");
  EXPECT_EQ(io::temporary_of(".g-0001.old-9-ffffffff"), "g-0001");
  EXPECT_EQ(io::temporary_of(".g-0001.tmp-4194304-ffffffff"), "g-0001");  // PID_MAX_LIMIT
  // Process ids the kernel never writes: a leading zero, 0, beyond 2^22 (also past 2^32 and 2^64).
  for (const char* name : {".summary.csv.tmp-1-a", ".x.tmp-12-0a1b2c3", ".x.tmp-12-0a1b2c3d4", "x.tmp-1-0a1b2c3d",
                           ".x.tmp--0a1b2c3d", ".tmp-1-0a1b2c3d", ".series.csv.tmp-099999-deadbeef",
                           ".series.csv.tmp-0-deadbeef", ".series.csv.tmp-4194305-deadbeef",
                           ".series.csv.tmp-4294967297-deadbeef", ".series.csv.tmp-99999999999999999999-deadbeef"}) {
    EXPECT_EQ(io::temporary_of(name), "") << name;
    EXPECT_FALSE(io::is_temporary_name(name)) << name;
  }
}

// A user's file named like a temporary of a recorded name but with a PID sgfpt never writes
// survives --force (it was deleted: "099999" parsed as the dead process 99999).
TEST_F(Ownership, ATemporaryNameWithANonCanonicalPidIsTheUsers) {
  ASSERT_EQ(run("t2").code, 0);
  for (const char* name : {".series.csv.tmp-099999-deadbeef", ".series.csv.tmp-0-deadbeef",
                           ".series.csv.tmp-99999999999999999999-deadbeef"})
    write_text(dir() / "t2" / name, "precious");
  const auto r = run("t2", "--force");
  EXPECT_EQ(r.code, 2) << r.err;
  for (const char* name : {".series.csv.tmp-099999-deadbeef", ".series.csv.tmp-0-deadbeef",
                           ".series.csv.tmp-99999999999999999999-deadbeef"})
    EXPECT_EQ(read_text(dir() / "t2" / name), "precious") << name;
}

// A zombie (killed, its parent not yet reaping it) writes nothing: its temporaries are stale.
TEST(ProcessAlive, AZombieIsNotAWriter) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  // Not reaped yet: a zombie once it has exited.
  bool zombie = false;
  for (int i = 0; i < 2000 && !zombie; ++i) {
    std::ifstream in("/proc/" + std::to_string(child) + "/stat");
    std::string stat;
    std::getline(in, stat);
    zombie = stat.size() > stat.rfind(')') + 2 && stat[stat.rfind(')') + 2] == 'Z';
    if (!zombie) ::usleep(1000);
  }
  ASSERT_TRUE(zombie);
  EXPECT_FALSE(io::process_alive(child));
  EXPECT_TRUE(io::process_alive(::getppid()));  // a live one
  int status = 0;
  ::waitpid(child, &status, 0);
}

// An accuracy study's experiment file inside DIR is one of its inputs: --force must not remove
// it with the old study (only the study file itself was checked).
TEST_F(Ownership, AccuracyForceKeepsTheExperimentFileItReads) {
  const std::string study = R"({"name": "a", "experiment": "EXP", "modes": ["closed_loop"],
      "candidates": [{"kind": "euler", "steps": [1e-3, 5e-4]}]})";
  write_text(dir() / "a.json", std::string(study).replace(study.find("EXP"), 3, "e.json"));
  ASSERT_EQ(suite_test::sgfpt_in(dir(), "accuracy a.json --out a1 -q --no-timings").code, 0);
  // The experiment copied into the study's directory and recorded there (a forged line: what
  // sgfpt could have written), the study pointed at it.
  fs::copy_file(dir() / "e.json", dir() / "a1" / "exp.json");
  std::ofstream(dir() / "a1" / ".sgfpt-manifest.jsonl", std::ios::app) << "\"exp.json\"\n";
  write_text(dir() / "b.json", std::string(study).replace(study.find("EXP"), 3, "a1/exp.json"));
  const auto r = suite_test::sgfpt_in(dir(), "accuracy b.json --out a1 --force -q --no-timings");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(fs::exists(dir() / "a1" / "exp.json"));
}
