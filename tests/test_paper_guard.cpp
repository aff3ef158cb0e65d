// The paper guard: the six descriptors of experiments/paper/ must write byte-identical
// series.csv files through every change of the code. The SHA-256 values were taken from the
// series of the first complete reproduction (before the generic core); coreutils' sha256sum
// computes the digest here, so no hashing code of ours is under test. A build with
// -march=native may contract multiply-adds into FMAs and is exempt (none of our presets is).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

struct Guarded {
  const char* name;
  const char* sha256;
};

constexpr Guarded kPaperSeries[] = {
    {"affine_adaptive", "7c5462c78f547100f0bac7309dae980b524644ae8916f03024723b351244343f"},
    {"affine_nonadaptive", "d09b0e58fbb072293c8d748821b1b9dd3ee0a13aafa99cfb41467b857857cd43"},
    {"fully_soft_adaptive", "6343553e643d7943bf4e2622d76a06251391f247129a1725ebb7e6ba31e9c0dc"},
    {"fully_soft_nonadaptive", "57d5a5da44784c1494630fb86ee11fc73a6f23bd109ca7dbcedfd7ee1f6b3ee6"},
    {"soft_adaptive", "6785747d811b4bdd91557819e01cf79dc6073392ec34302f8066f79545c825e0"},
    {"soft_nonadaptive", "79d4451a222dc7e63535ce9db9cdf9f2f09a876b24fedfd9a5283838fc5fbff8"},
};

std::string sha256_of(const fs::path& file) {
  const std::string cmd = "sha256sum '" + file.string() + "'";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return "";
  char digest[65] = {};
  const std::size_t n = std::fread(digest, 1, 64, p);
  ::pclose(p);
  return std::string(digest, n);
}

class PaperGuard : public ::testing::TestWithParam<Guarded> {};

TEST_P(PaperGuard, SeriesIsByteIdentical) {
  const Guarded g = GetParam();
  const fs::path dir = fs::temp_directory_path() /
                       ("sgfpt_guard_" + std::to_string(::getpid()) + "_" + g.name);
  const std::string cmd = std::string(SGFPT_EXE) + " run --quiet " + SGFPT_SOURCE_DIR +
                          "/experiments/paper/" + g.name + ".json --out " + dir.string();
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
  EXPECT_EQ(sha256_of(dir / "series.csv"), g.sha256) << g.name;
  std::error_code ec;
  fs::remove_all(dir, ec);  // our own scratch directory
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperGuard, ::testing::ValuesIn(kPaperSeries),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
