// Every file sgfpt writes reads back (issue 33, item 6 and the minor items of output text): a
// suite's summary.csv with text values holding line breaks, commas, quotes and control
// characters is read by report, plot and compare (pandas: python/tests/test_roundtrip.py); a
// NUL byte in a grid string is refused at load; report embeds images only through bounded
// reads; report.html/.md show control characters escaped, as do terminal messages; run ids that
// are names sgfpt writes into a suite directory are refused.
#include <sys/stat.h>

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "report_test_util.hpp"
#include "suite_test_util.hpp"
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/suite_files.hpp>
#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/plot/report_internal.hpp>

namespace {
namespace fs = std::filesystem;
using cli_test::quoted;
using cli_test::slurp;
using nlohmann::json;

const std::string& kPng = report_test::kPngSignature;

// The text values of the suite test: every character CSV must quote, control characters, and
// the strings a type-guessing reader takes for numbers or missing values.
const std::vector<std::string> kTexts = {"a\nb", "c,d", "e\"f", "g\rh", "\r\n", "", "nan",
                                         "1.5", "x\x1b[2Jy\x7f", "\xc3\xa9 \"q\",\n\"r\""};

// Bytes a browser or a terminal would take as control characters (tab and line breaks aside).
bool has_raw_control(const std::string& text) {
  for (unsigned char c : text)
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c == 0x7f) return true;
  return false;
}

class RoundTrip : public cli_test::ScratchTest {
 protected:
  // A quick run directory made by `sgfpt run` from `d`.
  fs::path run_dir(const json& d, const std::string& name = "R") {
    const fs::path file = write(name + ".json", d.dump());
    const cli_test::Result r = sgfpt("run " + quoted(file) + " --out " + quoted(dir_ / name) + " -q");
    EXPECT_EQ(r.status, 0) << r.err;
    return dir_ / name;
  }
  static json quick() {
    json d = json::parse(suite_test::quick_base(0.05, 10));
    d["metrics"]["from"] = 0.0;  // metrics for compare and plot
    return d;
  }
};

TEST(CsvReader, QuotedFieldsHoldLineBreaksCommasAndQuotes) {
  suite_test::TempDir tmp("csv_reader");
  suite_test::write_text(tmp / "t.csv",
                         "a,\"b\nc\",d\r\n"  // a quoted header name
                         "1,\"x\ny\",\"p,q\"\n"
                         "\n"  // a blank line between records
                         "2,\"\"\"\",\"\r\n\"\r\n"
                         "3,,\"\"\n"
                         "4,\"\",\"last\"");  // no line break at the end
  const sgfpt::plot::Table t = sgfpt::plot::read_table(tmp / "t.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"a", "b\nc", "d"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"1", "x\ny", "p,q"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"2", "\"", "\r\n"}));
  EXPECT_EQ(t.rows[2], (std::vector<std::string>{"3", "", ""}));
  EXPECT_EQ(t.rows[3], (std::vector<std::string>{"4", "", "last"}));
  EXPECT_EQ(sgfpt::plot::read_header(tmp / "t.csv"), t.header);
}

TEST(CsvReader, AMalformedFileNamesTheLineItsRecordStartsOn) {
  suite_test::TempDir tmp("csv_reader_bad");
  suite_test::write_text(tmp / "fields.csv", "a,b\n\"1\n\",2\n3\n");
  try {
    sgfpt::plot::read_table(tmp / "fields.csv");
    FAIL() << "read a row of 1 field";
  } catch (const sgfpt::plot::PlotInputError& e) {
    EXPECT_NE(std::string(e.what()).find("fields.csv:4: 1 fields, the header has 2"), std::string::npos) << e.what();
  }
  suite_test::write_text(tmp / "open.csv", "a,b\n1,2\n3,\"4\n5,6\n");
  try {
    sgfpt::plot::read_table(tmp / "open.csv");
    FAIL() << "read an open quote";
  } catch (const sgfpt::plot::PlotInputError& e) {
    EXPECT_NE(std::string(e.what()).find("open.csv:3: a quoted field is not closed"), std::string::npos) << e.what();
  }
}

// A series' time span and its downsampled copy, record by record.
TEST(CsvReader, SeriesHelpersReadRecords) {
  suite_test::TempDir tmp("csv_series");
  suite_test::write_text(tmp / "s.csv", "t,\"q\n1\"\n0,1\n0.5,2\n1,3\n1.5,4\n");
  EXPECT_TRUE(sgfpt::plot::has_data_row(tmp / "s.csv"));
  const auto span = sgfpt::plot::time_span(tmp / "s.csv");
  ASSERT_TRUE(span);
  EXPECT_EQ(span->first, 0.0);
  EXPECT_EQ(span->second, 1.5);
  sgfpt::plot::downsample_csv(tmp / "s.csv", tmp / "d.csv", 3);
  EXPECT_EQ(suite_test::read_text(tmp / "d.csv"), "t,\"q\n1\"\n0,1\n1.5,4\n");
  suite_test::write_text(tmp / "h.csv", "t,\"q\n1\"\n\n");
  EXPECT_FALSE(sgfpt::plot::has_data_row(tmp / "h.csv"));
}

// M6: a grid over /description with text values; two blocks paired sample for sample, so that
// compare has something to compare.
TEST_F(RoundTrip, SuiteWithTextValuesIsReadByReportPlotAndCompare) {
  json alt = quick();
  alt["controller"]["adaptation"]["A"] = -6.0;
  const json suite = {{"name", "t"},
                      {"grid", {{{"name", "base"}, {"base", quick()}, {"parameters", {{"/description", kTexts}}}},
                                {{"name", "alt"}, {"base", alt}, {"parameters", {{"/description", kTexts}}}}}}};
  const fs::path file = write("t.suite.json", suite.dump());
  const fs::path s = dir_ / "S";
  cli_test::Result r = sgfpt("suite " + quoted(file) + " --out " + quoted(s) + " -q -j 2");
  ASSERT_EQ(r.status, 0) << r.err;

  const sgfpt::plot::Table t = sgfpt::plot::read_table(s / "summary.csv");
  ASSERT_EQ(t.rows.size(), 2 * kTexts.size());
  const std::size_t col = t.require("/description");
  for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_EQ(t.rows[i][col], kTexts[i % kTexts.size()]) << i;

  r = sgfpt("compare " + quoted(s) + " --baseline base -q");
  EXPECT_TRUE(r.status == 0 || r.status == 4) << r.status << " " << r.err;  // 4: no gnuplot
  const sgfpt::plot::Table c = sgfpt::plot::read_table(s / "compare.csv");
  EXPECT_FALSE(c.rows.empty());
  EXPECT_EQ(c.rows.front()[c.require("n_pairs")], std::to_string(kTexts.size()));

  r = sgfpt("plot " + quoted(s) + " -q");
  EXPECT_TRUE(r.status == 0 || r.status == 4) << r.status << " " << r.err;

  r = sgfpt("report " + quoted(s) + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(s / "report.html"), md = slurp(s / "report.md");
  EXPECT_NE(html.find("20 runs in 2 blocks (base, alt)"), std::string::npos);
  EXPECT_NE(html.find("compare.csv, block alt"), std::string::npos);
  EXPECT_FALSE(has_raw_control(html));
  EXPECT_FALSE(has_raw_control(md));
}

// A NUL byte cannot round-trip through CSV readers (pandas' C reader cuts the field there): a
// grid string holding one is refused at load, at its pointer, before anything is written.
TEST_F(RoundTrip, NulInAGridStringIsRefusedAtItsPointer) {
  const json suite = {{"name", "t"},
                      {"grid", {{"base", quick()}, {"parameters", {{"/description", {"ok", std::string("a\0b", 3)}}}}}}};
  const fs::path file = write("t.suite.json", suite.dump());
  for (const char* command : {"validate ", "suite "}) {
    const cli_test::Result r =
        sgfpt(command + quoted(file) + (std::string(command) == "suite " ? " --out " + quoted(dir_ / "S") : ""));
    EXPECT_EQ(r.status, 2) << command << r.err;
    EXPECT_NE(r.err.find("error: /grid/parameters/~1description/1: a string with a NUL byte"), std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "S"));
}

// M7: a PNG above 50 MiB (sparse: nothing is read), a FIFO and a link out of the directory are
// named with why instead of embedded; the report is still written, exit 0, without blocking.
TEST_F(RoundTrip, ReportEmbedsOnlyBoundedRegularFilesOfItsDirectory) {
  const fs::path run = run_dir(quick());
  // PNGs the run's manifest records (as plot's figures), the big one since replaced by 60 MiB.
  for (const char* name : {"small.png", "big.png"}) sgfpt::io::record_in_manifest(run, name);
  suite_test::write_text(run / "small.png", kPng + "tiny");
  {
    std::ofstream big(run / "big.png", std::ios::binary);
    big << kPng;
  }
  fs::resize_file(run / "big.png", 60u << 20);
  cli_test::Result r = sgfpt("report " + quoted(run) + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(run / "report.html"), md = slurp(run / "report.md");
  EXPECT_LT(html.size(), 1u << 20);  // nothing of big.png in it
  for (const std::string& text : {html, md})
    EXPECT_NE(text.find("big.png: not embedded: it is 62914560 bytes, above the limit of 50 MiB per image"),
              std::string::npos);
  EXPECT_NE(r.err.find("note: big.png: not embedded"), std::string::npos) << r.err;
  EXPECT_NE(html.find("<figure data-file=\"small.png\">"), std::string::npos);
  EXPECT_EQ(html.find("<figure data-file=\"big.png\">"), std::string::npos);
  EXPECT_EQ(md.find("](big.png)"), std::string::npos);
  EXPECT_NE(md.find("![small.png](small.png)"), std::string::npos);
  // A FIFO or a link is not sgfpt's, even at a recorded name: the report is refused before it
  // reads anything (ReportFigures below: how write_report would show them).
  fs::remove(run / "small.png");
  ASSERT_EQ(::mkfifo((run / "small.png").c_str(), 0600), 0);
  r = sgfpt("report " + quoted(run) + " -q");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("small.png"), std::string::npos) << r.err;
}

// The same judged from metadata alone, as write_report sees the directory.
TEST(ReportFigures, OnlyBoundedRegularFilesOfTheDirectoryAreEmbedded) {
  suite_test::TempDir tmp("report_figures");
  const fs::path dir = tmp / "d";
  fs::create_directory(dir);
  suite_test::write_text(dir / "small.png", kPng);
  suite_test::write_text(tmp / "outside.png", kPng);
  fs::create_symlink(tmp / "outside.png", dir / "link_out.png");
  fs::create_symlink("small.png", dir / "link_in.png");
  fs::create_symlink("nothing.png", dir / "dangling.png");
  fs::create_directory(dir / "sub.png");
  ASSERT_EQ(::mkfifo((dir / "pipe.png").c_str(), 0600), 0);
  suite_test::write_text(dir / "big.png", kPng);
  fs::resize_file(dir / "big.png", 60u << 20);  // sparse: truncate -s 60M
  std::map<std::string, std::string> why;
  for (const auto& f : sgfpt::plot::figure_files(dir)) why[f.name] = f.not_embedded;
  ASSERT_EQ(why.size(), 7u);
  EXPECT_EQ(why["small.png"], "");
  EXPECT_EQ(why["link_in.png"], "");
  EXPECT_EQ(why["big.png"], "big.png: not embedded: it is 62914560 bytes, above the limit of 50 MiB per image");
  EXPECT_EQ(why["pipe.png"], "pipe.png: not embedded: it is a FIFO (named pipe)");
  EXPECT_EQ(why["sub.png"], "sub.png: not embedded: it is a directory");
  EXPECT_EQ(why["link_out.png"], "link_out.png: not embedded: it is a symbolic link to " +
                                     fs::canonical(tmp / "outside.png").string() + ", outside the directory");
  EXPECT_TRUE(why["dangling.png"].starts_with("dangling.png: not embedded: it is a symbolic link to nothing readable"))
      << why["dangling.png"];
}

// The total: the images embedded stay within it together, in name order (limits made small).
TEST(ReportFigures, TheTotalBoundsTheEmbeddedImagesTogether) {
  suite_test::TempDir tmp("report_total");
  for (const char* name : {"a.png", "b.png", "c.png"}) suite_test::write_text(tmp / name, std::string(60, 'x'));
  suite_test::write_text(tmp / "d.png", std::string(20, 'x'));
  suite_test::write_text(tmp / ".hidden.png", "x");
  suite_test::write_text(tmp / "e.txt", "x");
  const auto files = sgfpt::plot::figure_files(tmp.path, 100, 150);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].name, "a.png");
  EXPECT_EQ(files[0].not_embedded, "");
  EXPECT_EQ(files[1].not_embedded, "");
  EXPECT_EQ(files[2].not_embedded,
            "c.png: not embedded: it is 60 bytes and the figures embedded before it 120 bytes: together "
            "above the limit of 150 bytes for all figures");
  EXPECT_EQ(files[3].not_embedded, "");  // 140 bytes in all
  EXPECT_EQ(sgfpt::plot::kMaxFigureBytes, 50u << 20);
}

// Text from files with NUL and other control characters: escaped in report.html and report.md.
TEST_F(RoundTrip, ReportShowsControlCharactersEscaped) {
  json d = quick();
  d["name"] = std::string("n\0m\x1b]0;t\x07", 9);
  d["description"] = std::string("d\0e\x01\x1b[2J\x7f\xc2\x9b end", 15);
  const fs::path run = run_dir(d);
  const cli_test::Result r = sgfpt("report " + quoted(run) + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(run / "report.html"), md = slurp(run / "report.md");
  EXPECT_FALSE(has_raw_control(html));
  EXPECT_FALSE(has_raw_control(md));
  EXPECT_EQ(html.find("\xc2\x9b"), std::string::npos);
  EXPECT_NE(html.find("d\\x00e\\x01\\x1b[2J\\x7f\\xc2\\x9b end"), std::string::npos);
  EXPECT_NE(html.find("<h1>Run n\\x00m\\x1b]0;t\\x07</h1>"), std::string::npos);
  EXPECT_NE(md.find("d\\\\x00e\\\\x01\\\\x1b\\[2J\\\\x7f\\\\xc2\\\\x9b end"), std::string::npos);  // \ and [ escaped
}

TEST(Printable, EscapesControlsAndInvalidUtf8AndKeepsTheRest) {
  using sgfpt::io::printable;
  EXPECT_EQ(printable("plain /a/b ~ \\x"), "plain /a/b ~ \\x");
  EXPECT_EQ(printable(std::string("\x1b[2Jx\0\n\t\x7f", 9)), "\\x1b[2Jx\\x00\\x0a\\x09\\x7f");
  EXPECT_EQ(printable("\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");  // é € 😀
  EXPECT_EQ(printable("\xc2\x9b" "1m"), "\\xc2\\x9b1m");  // a C1 control (CSI), valid UTF-8
  EXPECT_EQ(printable("\xc2\xa0"), "\xc2\xa0");           // U+00A0, just past the C1 controls
  EXPECT_EQ(printable("\x80"), "\\x80");                  // a lone continuation byte
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");         // overlong '/'
  EXPECT_EQ(printable("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");  // overlong, three bytes
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(printable("\xf5"), "\\xf5");
  EXPECT_EQ(printable("\xe2\x82"), "\\xe2\\x82");  // cut short
  EXPECT_EQ(printable("\xe2\x82x"), "\\xe2\\x82x");
  const std::string nasty("\x1b\xff\xc2\x9b\x80\xe2\x82", 7);
  EXPECT_EQ(printable(printable(nasty)), printable(nasty));
}

// Terminal messages quote input keys escaped: an escape sequence in a key is not sent raw.
TEST_F(RoundTrip, MessagesShowControlCharactersInKeysEscaped) {
  json d = quick();
  d["\x1b[2Jx"] = 1;
  d["plant"]["\x1b]0;pwned\x07"] = 2;
  const fs::path file = write("d.json", d.dump());
  const cli_test::Result r = sgfpt("validate " + quoted(file));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(has_raw_control(r.err)) << r.err;
  EXPECT_NE(r.err.find("error: /\\x1b[2Jx: unknown key '\\x1b[2Jx'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: /plant/\\x1b]0;pwned\\x07: "), std::string::npos) << r.err;
  // and a path given on the command line, in an error about it
  const cli_test::Result p = sgfpt("report " + quoted(dir_ / "no\x1b[2Jsuch"));
  EXPECT_EQ(p.status, 2) << p.err;
  EXPECT_FALSE(has_raw_control(p.err)) << p.err;
}

// Listed experiments whose run ids are names sgfpt writes into the suite directory (report,
// compare, plot's figures): refused at load, at the experiment's pointer.
TEST_F(RoundTrip, RunIdsThatAreFilesSgfptWritesIntoTheSuiteAreRefused) {
  for (const char* name : {"report.html", "report.md", "compare.csv", "compare.provenance.json",
                           "distributions.dat", "base_metrics.svg", "stats.csv"}) {
    json d = quick();
    d["name"] = name;
    const fs::path file = write("t.suite.json", json{{"name", "t"}, {"experiments", {d}}}.dump());
    const fs::path out = dir_ / (std::string("S_") + name);
    const cli_test::Result r = sgfpt("suite " + quoted(file) + " --out " + quoted(out) + " -q");
    EXPECT_EQ(r.status, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find(std::string("error: /experiments/0: run id '") + name + "' (from the name) is the name of a file sgfpt writes"),
              std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << name;
  }
  for (const char* name : {"report", "report.html.x", "summary", "my-run"})
    EXPECT_FALSE(sgfpt::io::suite_files::is_suite_file_name(name)) << name;
}

// The one list covers what the writers write: plot's image formats and the sidecar names.
TEST(SuiteFiles, TheListCoversTheWritersNames) {
  namespace sf = sgfpt::io::suite_files;
  for (const char* format : sgfpt::plot::kFormats)
    EXPECT_TRUE(sf::is_suite_file_name(std::string("x_kind.") + format)) << format;
  for (const char* name : {sf::kSummary, sf::kStats, sf::kCompare, sf::kReportMarkdown, sf::kReportHtml})
    EXPECT_TRUE(sf::is_suite_file_name(name)) << name;
  EXPECT_TRUE(sf::is_suite_file_name("stats.provenance.json"));
  EXPECT_TRUE(sf::is_suite_file_name("compare.gp"));
}

}  // namespace
