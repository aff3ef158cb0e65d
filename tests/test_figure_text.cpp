// The one function that makes text from data safe for a figure (plot::figure_text, and
// dat_field for a .dat's text fields), and io::check_claim, the check of every name plot and
// compare will write before they write the first.
#include <gtest/gtest.h>

#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_marker.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

#include <filesystem>
#include <string>

#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
namespace plot = sgfpt::plot;
namespace io = sgfpt::io;

}  // namespace

TEST(FigureText, ControlsSeparatorsAndInvalidUtf8AreShownAsHexBytes) {
  const std::pair<std::string, std::string> cases[] = {
      {"line1\nline2", "line1\\x0aline2"},
      {"cr\r\ttab", "cr\\x0d\\x09tab"},
      {"esc\x1b[31m", "esc\\x1b[31m"},
      {std::string("nul\0del\x7f", 8), "nul\\x00del\\x7f"},
      {"nel\xc2\x85 csi\xc2\x9b", "nel\\xc2\\x85 csi\\xc2\\x9b"},  // C1 controls
      {"ls\xe2\x80\xa8ps\xe2\x80\xa9", "ls\\xe2\\x80\\xa8ps\\xe2\\x80\\xa9"},
      {"bad\xff lone\xc2", "bad\\xff lone\\xc2"},
      // Printable text is kept as it is: quotes, backquotes, backslashes, commas, UTF-8.
      {"it's `x` \\ \"q\", Λ (kinematics.lambda) ±φ µrad", "it's `x` \\ \"q\", Λ (kinematics.lambda) ±φ µrad"},
      {"\xe2\x80\xa7 \xe2\x80\xaa", "\xe2\x80\xa7 \xe2\x80\xaa"},  // U+2027, U+202A: not line breaks
  };
  for (const auto& [in, out] : cases) {
    SCOPED_TRACE(::testing::PrintToString(in));
    EXPECT_EQ(plot::figure_text(in), out);
    EXPECT_EQ(plot::figure_text(out), out);  // idempotent
    EXPECT_TRUE(plot::is_figure_text(out));
    EXPECT_EQ(plot::is_figure_text(in), in == out);
  }
}

TEST(FigureText, DatFieldsHoldNoSeparatorNorQuote) {
  EXPECT_EQ(plot::dat_field("\"a, b\"\n"), "'a; b'\\x0a");
  EXPECT_EQ(plot::dat_field("-8, 2.5"), "-8; 2.5");
  // quote() is figure_text in gnuplot's single quotes, a quote doubled.
  EXPECT_EQ(plot::quote("it's\n`x`"), "'it''s\\x0a`x`'");
  EXPECT_EQ(plot::title_line("a\x1b b"), "set title 'a\\x1b b' noenhanced\n");
}

// check_claim refuses what claim_output refuses and records nothing.
TEST(CheckClaim, RefusesWhatClaimOutputRefusesAndRecordsNothing) {
  suite_test::TempDir d("check_claim");
  const fs::path dir = d / "plots";
  fs::create_directories(dir);
  io::write_marker(dir, io::OutputKind::plot);
  suite_test::write_text(dir / "mine.txt", "mine\n");
  fs::create_directories(dir / "mine");
  EXPECT_THROW(io::check_claim(dir / "mine.txt"), io::OutputRefused);
  EXPECT_THROW(io::check_claim(dir / "mine", /*directory=*/true), io::OutputRefused);
  EXPECT_THROW(io::check_claim(dir / "mine"), io::OutputRefused);  // a directory where a file would go
  EXPECT_THROW(io::claim_output(dir / "mine.txt"), io::OutputRefused);

  EXPECT_NO_THROW(io::check_claim(dir / "new.dat"));  // free, and not recorded by the check
  EXPECT_EQ(io::read_manifest(dir).count("new.dat"), 0u);
  io::claim_output(dir / "new.dat");
  EXPECT_EQ(io::read_manifest(dir).count("new.dat"), 1u);
  suite_test::write_text(dir / "new.dat", "ours\n");
  EXPECT_NO_THROW(io::check_claim(dir / "new.dat"));  // recorded: sgfpt's to overwrite

  // Outside any directory sgfpt made: only a file that exists is refused.
  suite_test::write_text(d / "loose.txt", "x\n");
  EXPECT_THROW(io::check_claim(d / "loose.txt"), io::OutputRefused);
  EXPECT_NO_THROW(io::check_claim(d / "absent.txt"));
  EXPECT_FALSE(fs::exists(d / io::kManifestName));
}
