// I/O faults (issue 8), through `sgfpt run` and `sgfpt suite`: an output directory that cannot
// be created (its parent is a file; under /proc), a full disk (a 64 KiB tmpfs), a read-only
// results tree (a tmpfs remounted read-only: root ignores permission bits). Each must exit 1
// with a clear message and leave no partial result under the final name: for `run`, DIR does
// not exist (or the old DIR is intact with --force) and no temporary directory is left; for
// `suite`, whose DIR is created first so that it can be resumed, every run directory present is
// complete and summary.csv is absent. The tmpfs cases are skipped where mounting is not
// permitted (not root, or no CAP_SYS_ADMIN).
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using suite_test::read_text;
using suite_test::write_text;

// A tmpfs of `size` mounted on `dir` (created), unmounted when destroyed.
struct Tmpfs {
  fs::path dir;
  std::string error;  // empty when mounted
  Tmpfs(fs::path d, const std::string& size) : dir(std::move(d)) {
    fs::create_directories(dir);
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, ("size=" + size).c_str()) != 0) error = std::strerror(errno);
  }
  ~Tmpfs() {
    if (error.empty()) ::umount2(dir.c_str(), MNT_DETACH);
  }
  bool remount(unsigned long flags, const std::string& data = "") const {
    return ::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | flags, data.empty() ? nullptr : data.c_str()) == 0;
  }
};

#define MOUNT_OR_SKIP(fs_)                                                                  \
  if (!(fs_).error.empty())                                                                 \
  GTEST_SKIP() << "cannot mount a tmpfs on " << (fs_).dir << " (" << (fs_).error            \
               << "): needs root or CAP_SYS_ADMIN"

class IoFault : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    t_ = std::make_unique<suite_test::TempDir>("io_" + name);
    json d = json::parse(read_text(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_nonadaptive.json"));
    write_text(*t_ / "long.json", d.dump());  // 10 s: 10000 rows, about 2.5 MB of series.csv
    d["duration"] = 0.01;
    d["output"]["every"] = 100;  // one row: every file of the run fits in one page
    write_text(*t_ / "small.json", d.dump());
    json suite = {{"name", "io"},
                  {"grid", {{"name", "grid"}, {"base", d}, {"parameters", {{"/kinematics/lambda", {2, 3, 4, 5}}}}}}};
    write_text(*t_ / "small.suite.json", suite.dump());
    suite["grid"]["base"]["duration"] = 1.0;
    suite["grid"]["base"]["output"]["every"] = 1;
    write_text(*t_ / "big.suite.json", suite.dump());
  }
  const fs::path& dir() const { return t_->path; }
  suite_test::Result sgfpt(const std::string& args) const { return suite_test::sgfpt(args + " -q", dir()); }
  std::string run(const fs::path& out, const char* which = "long.json") const {
    return "run '" + (dir() / which).string() + "' --out '" + out.string() + "'";
  }
  std::string suite(const fs::path& out, const char* which = "small.suite.json") const {
    return "suite '" + (dir() / which).string() + "' --out '" + out.string() + "' -j 1";
  }
  static std::vector<std::string> entries(const fs::path& d) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  // A suite's DIR after a failure: resumable, no summary.csv, complete run directories only.
  static void expect_resumable(const fs::path& d) {
    ASSERT_TRUE(fs::exists(d / "suite.json"));
    EXPECT_FALSE(fs::exists(d / "summary.csv"));
    for (const std::string& name : entries(d)) {
      if (name == sgfpt::io::kMarkerName || name == sgfpt::io::kManifestName || name == "inputs") continue;
      EXPECT_FALSE(name.starts_with(".")) << "leftover " << name;
      if (fs::is_directory(d / name)) {
        EXPECT_TRUE(fs::exists(d / name / "summary.json")) << name;
      }
    }
  }
  std::unique_ptr<suite_test::TempDir> t_;
};

using Strings = std::vector<std::string>;

TEST_F(IoFault, RunIntoADirectoryUnderAFile) {
  write_text(dir() / "file", "x");
  const auto r = sgfpt(run(dir() / "file" / "out"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("error: cannot create " + (dir() / "file").string() + ": Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir() / "file"), "x");
}

TEST_F(IoFault, RunUnderProc) {
  const fs::path out = "/proc/sgfpt_io_fault_" + std::to_string(::getpid()) + "/out";
  const auto r = sgfpt(run(out));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("error: cannot create /proc/"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out.parent_path()));
}

TEST_F(IoFault, RunOnAFullDiskWhileStreamingTheSeries) {
  Tmpfs disk(dir() / "disk", "64k");
  MOUNT_OR_SKIP(disk);
  const auto r = sgfpt(run(disk.dir / "out"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("series.csv: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(entries(disk.dir), Strings{});  // no DIR, no temporary directory
}

TEST_F(IoFault, RunOnADiskThatFillsUpAtSummaryJson) {
  Tmpfs disk(dir() / "disk", "64k");
  MOUNT_OR_SKIP(disk);
  // Leave four pages: the marker, the manifest, experiment.json and series.csv take one each,
  // summary.json finds none.
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  write_text(disk.dir / "filler", std::string(64 * 1024 - 4 * page, '\0'));
  const auto r = sgfpt(run(disk.dir / "out", "small.json"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("summary.json: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(entries(disk.dir), Strings{"filler"});
}

TEST_F(IoFault, RunWithForceOnAFullDiskKeepsTheOldDirectory) {
  Tmpfs disk(dir() / "disk", "64k");
  MOUNT_OR_SKIP(disk);
  fs::create_directories(disk.dir / "out");
  sgfpt::io::write_marker(disk.dir / "out", sgfpt::io::OutputKind::run);
  sgfpt::io::record_in_manifest(disk.dir / "out", "summary.json");
  write_text(disk.dir / "out" / "summary.json", "old");
  const auto r = sgfpt(run(disk.dir / "out") + " --force");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(entries(disk.dir), Strings{"out"});
  EXPECT_EQ(entries(disk.dir / "out"), (Strings{".sgfpt-manifest.jsonl", ".sgfpt-output.json", "summary.json"}));
  EXPECT_EQ(read_text(disk.dir / "out" / "summary.json"), "old");
}

TEST_F(IoFault, RunIntoAReadOnlyTree) {
  Tmpfs disk(dir() / "ro", "1m");
  MOUNT_OR_SKIP(disk);
  ASSERT_EQ(sgfpt(run(disk.dir / "old", "small.json")).code, 0);
  const std::string before = read_text(disk.dir / "old" / "series.csv");
  ASSERT_TRUE(disk.remount(MS_RDONLY)) << std::strerror(errno);
  auto r = sgfpt(run(disk.dir / "results" / "new", "small.json"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  r = sgfpt(run(disk.dir / "old", "small.json") + " --force");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(entries(disk.dir), Strings{"old"});
  EXPECT_EQ(read_text(disk.dir / "old" / "series.csv"), before);
}

// Permission bits restrict only a user that is not root (root bypasses them).
TEST_F(IoFault, RunIntoADirectoryWithoutWritePermission) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "running as root, which ignores permission bits; RunIntoAReadOnlyTree covers a read-only tree";
  fs::create_directories(dir() / "locked");
  fs::permissions(dir() / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = sgfpt(run(dir() / "locked" / "out", "small.json"));
  fs::permissions(dir() / "locked", fs::perms::owner_all);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
  EXPECT_EQ(entries(dir() / "locked"), Strings{});
}

TEST_F(IoFault, SuiteIntoADirectoryUnderAFileOrUnderProc) {
  write_text(dir() / "file", "x");
  auto r = sgfpt(suite(dir() / "file" / "out"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("error: cannot create " + (dir() / "file").string() + ": Not a directory"), std::string::npos) << r.err;
  const fs::path proc = "/proc/sgfpt_io_fault_" + std::to_string(::getpid());
  r = sgfpt(suite(proc / "out"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("error: cannot create /proc/"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(proc));
}

TEST_F(IoFault, SuiteOnAFullDiskStopsResumableAndResumesOnceThereIsRoom) {
  Tmpfs disk(dir() / "disk", "64k");
  MOUNT_OR_SKIP(disk);
  const auto r = sgfpt(suite(disk.dir / "out", "big.suite.json"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("series.csv: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(entries(disk.dir), Strings{"out"});
  expect_resumable(disk.dir / "out");
  ASSERT_TRUE(disk.remount(0, "size=8m")) << std::strerror(errno);
  EXPECT_EQ(sgfpt(suite(disk.dir / "out", "big.suite.json") + " --resume").code, 0);
  EXPECT_TRUE(fs::exists(disk.dir / "out" / "summary.csv"));
}

TEST_F(IoFault, SuiteIntoAReadOnlyTree) {
  Tmpfs disk(dir() / "ro", "1m");
  MOUNT_OR_SKIP(disk);
  ASSERT_EQ(sgfpt(suite(disk.dir / "old")).code, 0);
  const std::string before = read_text(disk.dir / "old" / "summary.csv");
  ASSERT_TRUE(disk.remount(MS_RDONLY)) << std::strerror(errno);
  auto r = sgfpt(suite(disk.dir / "new"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  r = sgfpt(suite(disk.dir / "old") + " --force");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(entries(disk.dir), Strings{"old"});
  EXPECT_EQ(read_text(disk.dir / "old" / "summary.csv"), before);
}

// A resume that cannot write says which file and why (it once named a temporary file alone).
TEST_F(IoFault, ResumeOnAReadOnlyTreeSaysWhatAndWhy) {
  Tmpfs disk(dir() / "ro", "1m");
  MOUNT_OR_SKIP(disk);
  ASSERT_EQ(sgfpt(suite(disk.dir / "s")).code, 0);
  ASSERT_TRUE(disk.remount(MS_RDONLY)) << std::strerror(errno);
  auto r = sgfpt(suite(disk.dir / "s") + " --resume");  // complete: only summary.csv to write
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find((disk.dir / "s" / "summary.csv").string() + ": Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;
  ASSERT_TRUE(disk.remount(0)) << std::strerror(errno);
  fs::remove_all(disk.dir / "s" / "grid-0001");  // the test's own: a run to do
  ASSERT_TRUE(disk.remount(MS_RDONLY)) << std::strerror(errno);
  r = sgfpt(suite(disk.dir / "s") + " --resume");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
}

}  // namespace
