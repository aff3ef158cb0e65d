// What plot and compare write is safe whatever the text in the data or on the command line
// (reproductions of an adversarial trial): a string reaches a gnuplot script only as one
// single-quoted string without control characters, so a newline in a figure name cannot end a
// comment and let gnuplot run the backquoted command after it; grid values and run names with
// line breaks, ESC, C1 controls or line separators keep every .dat row whole and every .gp and
// .dat free of control characters; and a refusal (a file sgfpt did not write in the way, bad
// input) leaves the directory exactly as it was: checked before the first write.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/plot/plot_gnuplot.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using suite_test::read_text;
using suite_test::TempDir;
using suite_test::write_text;

using suite_test::have_gnuplot;


// The hostile strings: line breaks, tab, backquotes, quotes, backslashes, ESC, DEL, NUL, C1
// controls (NEL U+0085, CSI U+009B), the line and paragraph separators, invalid UTF-8.
std::vector<std::string> hostile() {
  return {"line1\nline2",        "cr\rx",          "tab\tx",          "back`touch PWNED`tick",
          "it's 'quoted'",       "back\\slash\\",  "esc\x1b[31mred",  "c1\xc2\x85x",
          "csi\xc2\x9b" "2J",    "ls\xe2\x80\xa8x", "ps\xe2\x80\xa9x", "del\x7f",
          std::string("nul\0x", 5), "bad\xff\xfe utf8", "lone\xc2"};
}

// The first byte of `text` that must not reach a gnuplot script or .dat (a control character
// other than the line ends, DEL, a C1 control, U+2028/U+2029, invalid UTF-8), described; empty
// when there is none.
std::string unsafe_byte(const std::string& text) {
  const auto u = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = u(i);
    const std::string at = " (byte " + std::to_string(b) + ") at offset " + std::to_string(i) + " after '" +
                           text.substr(i > 30 ? i - 30 : 0, std::min<std::size_t>(i, 30)) + "'";
    if (b == '\n') { ++i; continue; }
    if (b < 0x20 || b == 0x7f) return "a control character" + at;
    if (b < 0x80) { ++i; continue; }
    const std::size_t n = b >= 0xF0 && b <= 0xF4 ? 4 : b >= 0xE0 ? 3 : b >= 0xC2 && b <= 0xDF ? 2 : 0;
    if (n == 0 || i + n > text.size()) return "invalid UTF-8" + at;
    for (std::size_t k = 1; k < n; ++k)
      if ((u(i + k) & 0xC0) != 0x80) return "invalid UTF-8" + at;
    if (n == 2 && b == 0xC2 && u(i + 1) < 0xA0) return "a C1 control" + at;
    if (n == 3 && b == 0xE2 && u(i + 1) == 0x80 && (u(i + 2) == 0xA8 || u(i + 2) == 0xA9)) return "U+2028/9" + at;
    i += n;
  }
  return "";
}

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

// Every regular file below `root` (relative path -> content) and every directory.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = fs::relative(e.path(), root).string();
    out[rel] = e.is_regular_file() ? read_text(e.path()) : std::string("<dir>");
  }
  return out;
}

// The paths that differ between two snapshots (added, removed or changed), or "".
std::string changes(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after) {
  std::string out;
  for (const auto& [p, text] : after)
    if (!before.count(p)) out += " +" + p;
    else if (before.at(p) != text) out += " ~" + p;
  for (const auto& [p, text] : before)
    if (!after.count(p)) out += " -" + p;
  return out;
}

bool found_below(const fs::path& root, const std::string& name) {
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename() == name) return true;
  return false;
}

std::string experiment(const std::string& name, double duration = 0.6) {
  json e = json::parse(suite_test::quick_base(duration, 100));
  e["name"] = name;
  return e.dump();
}

// A Monte Carlo suite of two paired blocks a and b (three samples each): what compare compares.
fs::path mc_suite(const TempDir& d) {
  const std::string base = suite_test::quick_base(0.6, 100);  // metrics from 0.5 s
  const std::string block = R"(, "samples": 3, "seed": 5, "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}})";
  write_text(d / "mc.suite.json", R"({"name": "mc", "monte_carlo": [{"name": "a", "base": )" + base + block +
                                       R"(}, {"name": "b", "base": )" + base + block + "}]}");
  EXPECT_EQ(suite_test::sgfpt_in(d.path, "suite mc.suite.json --out M -q").code, 0);
  return d / "M";
}

}  // namespace

// quote() makes one gnuplot single-quoted string of any text: one line, no control character,
// every inner quote doubled; gnuplot reads back exactly the text inside (no backquote runs).
TEST(PlotSafety, QuoteIsOneInertGnuplotStringWhateverTheText) {
  TempDir d("plot_safety_quote");
  std::string script;
  std::vector<std::string> inner;  // what each string holds, as gnuplot is to print it
  for (const std::string& s : hostile()) {
    SCOPED_TRACE(::testing::PrintToString(s));
    const std::string q = sgfpt::plot::quote(s);
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '\'');
    EXPECT_EQ(q.back(), '\'');
    EXPECT_EQ(unsafe_byte(q), "");
    EXPECT_EQ(q.find('\n'), std::string::npos);
    std::string body = q.substr(1, q.size() - 2), undoubled;
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (body[i] == '\'') {
        ASSERT_TRUE(i + 1 < body.size() && body[i + 1] == '\'') << "a lone quote ends the string: " << q;
        ++i;
      }
      undoubled += body[i];
    }
    inner.push_back(undoubled);
    script += "print " + q + "\n";
  }
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  write_text(d / "p.gp", script);
  ASSERT_EQ(std::system(("cd '" + d.path.string() + "' && gnuplot p.gp 2> printed.txt").c_str()), 0)
      << read_text(d / "printed.txt");
  std::string expected;
  for (const std::string& s : inner) expected += s + "\n";
  EXPECT_EQ(read_text(d / "printed.txt"), expected);
  EXPECT_FALSE(fs::exists(d / "PWNED"));
}

// A figure named with a newline and a backquoted command: its script keeps its lines (the name's
// comment stays a comment), holds no control character, and gnuplot draws it without running
// the command.
TEST(PlotSafety, AHostileFigureNameCannotBreakOutOfItsScriptsComment) {
  TempDir d("plot_safety_script");
  const std::string body = "plot x title 'x'\n";
  const std::string benign = sgfpt::plot::script_text({"p", sgfpt::plot::title_line("t") + body});
  for (const std::string& name : hostile()) {
    SCOPED_TRACE(::testing::PrintToString(name));
    const std::string text = sgfpt::plot::script_text({name, sgfpt::plot::title_line(name) + body});
    EXPECT_EQ(unsafe_byte(text), "");
    EXPECT_EQ(lines(text), lines(benign));
  }
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const std::string name = "p\n`touch PWNED`";
  write_text(d / "s.gp", sgfpt::plot::script_text({name, sgfpt::plot::title_line(name) + body}));
  EXPECT_EQ(std::system(("cd '" + d.path.string() + "' && gnuplot -e \"fmt='png'; out='x.png'\" s.gp 2>/dev/null").c_str()), 0);
  EXPECT_TRUE(fs::exists(d / "x.png"));
  EXPECT_FALSE(fs::exists(d / "PWNED"));
}

// The trial's reproduction: compare --out "cmpo2/p<newline>`touch PWNED`.csv" made gnuplot create
// PWNED. A --out name with a control character, a C1 control or a separator is exit 2 now, and
// nothing is written.
TEST(PlotSafety, ACompareOutNameWithControlCharactersIsRefused) {
  TempDir d("plot_safety_compare_out");
  mc_suite(d);
  fs::create_directories(d / "cmpo2");
  for (const std::string& name : {std::string("p\n`touch PWNED`"), std::string("esc\x1b[2J"),
                                  std::string("nel\xc2\x85"), std::string("ls\xe2\x80\xa8")}) {
    SCOPED_TRACE(::testing::PrintToString(name));
    const auto r = suite_test::sgfpt_in(d.path, "compare M --baseline a -q --out 'cmpo2/" + name + ".csv'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("control character"), std::string::npos) << r.err;
    EXPECT_EQ(unsafe_byte(r.err), "") << "the message shows the name escaped";
    EXPECT_TRUE(fs::is_empty(d / "cmpo2"));
  }
  EXPECT_FALSE(found_below(d.path, "PWNED"));
  // A quote and a backslash are plain characters of a file name: drawn, read by its scripts.
  const auto r = suite_test::sgfpt_in(d.path, "compare M --baseline a -q --gnuplot /no/such/gnuplot --out \"cmpo2/it's\\\\.csv\"");
  EXPECT_EQ(r.code, 4) << r.err;
  const std::string gp = read_text(d / "cmpo2" / "it's\\.gp");
  EXPECT_NE(gp.find("'it''s\\.dat'"), std::string::npos) << gp;
  EXPECT_TRUE(fs::exists(d / "cmpo2" / "it's\\.dat"));
}

// A block named "-e" (letters, digits, '.', '_', '-' are a block name's) and a compare --out
// name starting with '-': gnuplot gets their scripts as ./NAME.gp, not as an option.
TEST(PlotSafety, ANameStartingWithADashIsAScriptNotAnOption) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  TempDir d("plot_safety_dash");
  write_text(d / "dash.suite.json", R"({"name": "dash", "grid": [{"name": "-e", "base": )" +
                                        suite_test::quick_base(0.6, 100) +
                                        R"(, "parameters": {"/kinematics/lambda": [2.0, 4.0]}}]})");
  ASSERT_EQ(suite_test::sgfpt_in(d.path, "suite dash.suite.json --out S -q").code, 0);
  auto r = suite_test::sgfpt_in(d.path, "plot S -q");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "S" / "-e_metrics.png"));
  mc_suite(d);
  r = suite_test::sgfpt_in(d.path, "compare M --baseline a -q --out ./-persist.csv");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "-persist.png"));
  EXPECT_TRUE(fs::exists(d / "-persist_distributions.png"));
}

// Grid values and run names with line breaks, ESC, C1 controls and separators: every .dat row
// is whole (the header's field count; one row per run) and no .gp or .dat holds a control
// character, for the suite's figures, a run's and an overlay's.
TEST(PlotSafety, HostileGridValuesAndRunNamesKeepTheFiguresIntact) {
  TempDir d("plot_safety_labels");
  json values = json::array();
  for (const std::string& v : hostile()) {
    if (v.find('\0') != std::string::npos) continue;  // refused as a grid value (summary.csv would cut it)
    try {
      (void)json(v).dump();  // throws for invalid UTF-8, which a JSON string cannot hold
      values.push_back(v);
    } catch (const json::exception&) {
    }
  }
  values.push_back("q\"uote,comma");
  json suite = {{"name", "labels"},
                {"experiments", {json::parse(experiment("esc\x1b[31mred\nx")), json::parse(experiment("nel\xc2\x85name"))}},
                {"grid", {{{"name", "g"}, {"base", json::parse(experiment("g"))}, {"parameters", {{"/description", values}}}}}}};
  write_text(d / "l.suite.json", suite.dump());
  const auto made = suite_test::sgfpt_in(d.path, "suite l.suite.json --out S -q");
  ASSERT_EQ(made.code, 0) << made.err;
  const fs::path s = d / "S";
  auto r = suite_test::sgfpt_in(d.path, "plot S -q --gnuplot /no/such/gnuplot");
  ASSERT_EQ(r.code, 4) << r.err;  // no gnuplot: the data and scripts are written all the same

  // g_metrics.dat: one whole row per grid run, each with the header's field count.
  std::istringstream dat(read_text(s / "g_metrics.dat"));
  std::string header;
  ASSERT_TRUE(std::getline(dat, header));
  ASSERT_TRUE(header.starts_with("# "));
  const auto fields = [](const std::string& line) { return 1 + std::count(line.begin(), line.end(), ','); };
  std::size_t rows = 0;
  for (std::string line; std::getline(dat, line);) {
    if (line.empty() || line.starts_with('#')) continue;
    EXPECT_EQ(fields(line), fields(header)) << line;
    EXPECT_EQ(line.find('"'), std::string::npos) << "a quote would take in the rest of the row: " << line;
    ++rows;
  }
  EXPECT_EQ(rows, values.size());

  // A run's figures (its name in their titles) and an overlay of the two runs (both fpt: the
  // names label them).
  std::vector<std::string> runs;
  for (const auto& e : fs::directory_iterator(s))
    if (e.is_directory() && !e.path().filename().string().starts_with("g-") && e.path().filename() != "inputs")
      runs.push_back(e.path().filename().string());
  ASSERT_EQ(runs.size(), 2u);
  for (const std::string& run : runs) {
    r = suite_test::sgfpt_in(d.path, "plot 'S/" + run + "' -q --gnuplot /no/such/gnuplot");
    EXPECT_EQ(r.code, 4) << r.err;
  }
  r = suite_test::sgfpt_in(d.path, "plot 'S/" + runs[0] + "' 'S/" + runs[1] + "' --overlay --out O -q --gnuplot /no/such/gnuplot");
  EXPECT_EQ(r.code, 4) << r.err;

  std::size_t scanned = 0;
  for (const fs::path& root : {s, d / "O"})
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".gp" && ext != ".dat" && e.path().filename().string().rfind("overlay_", 0) != 0) continue;
      ++scanned;
      EXPECT_EQ(unsafe_byte(read_text(e.path())), "") << e.path();
    }
  EXPECT_GE(scanned, 10u);  // the suite's 3 figures (script and data), the runs' 2 x 4 scripts, the overlay's
  const std::string titles = read_text(s / runs[0] / "tracking.gp") + read_text(s / runs[1] / "tracking.gp");
  EXPECT_NE(titles.find("'esc\\x1b[31mred\\x0ax: trajectory tracking'"), std::string::npos)
      << "the run's name, its controls shown as \\xNN";
  EXPECT_NE(titles.find("'nel\\xc2\\x85name: trajectory tracking'"), std::string::npos);
}

// The paths plot and compare print (what they wrote) show a directory's control characters as
// \xNN, as every message does: an --out DIR named with ESC [2J does not clear the terminal.
TEST(PlotSafety, PrintedPathsHoldNoControlCharacters) {
  TempDir d("plot_safety_printed");
  const std::string dir = "o\x1b[2Jx";
  const auto plot = [&](const std::string& gnuplot) {
    const std::string cmd = "cd '" + d.path.string() + "' && '" + SGFPT_EXE + "' plot --fixed-point "
                            "'{\"kind\": \"atanh_tanh\", \"D\": 0.3}' " + gnuplot + " --out '" + dir +
                            "' > out.txt 2> err.txt";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(plot("--gnuplot /no/such/gnuplot"), 4);  // no gnuplot: the scripts are written and listed
  const std::string err = read_text(d / "err.txt");
  EXPECT_NE(err.find("o\\x1b[2Jx/fixed_point.gp"), std::string::npos) << err;
  EXPECT_EQ(unsafe_byte(err), "");
  if (!have_gnuplot()) return;
  ASSERT_EQ(plot(""), 0) << read_text(d / "err.txt");
  const std::string out = read_text(d / "out.txt");
  EXPECT_NE(out.find("o\\x1b[2Jx/fixed_point.png"), std::string::npos) << out;
  EXPECT_EQ(unsafe_byte(out), "");
}

// A file sgfpt did not write, of a name plot or compare would write, is exit 2 with nothing
// changed (files, their contents and the manifest): every name is checked before the first
// write. Bad input to a new --out directory leaves no directory, nor its missing parents.
TEST(PlotSafety, RefusalsChangeNothing) {
  TempDir d("plot_safety_refusals");
  const std::string base = suite_test::quick_base(0.6, 100);
  write_text(d / "h.suite.json", R"({"name": "h", "grid": [{"name": "g", "base": )" + base +
                                     R"(, "parameters": {"/controller/adaptation/A": [-4.0, -8.0], "/kinematics/lambda": [2.0, 4.0]}}]})");
  ASSERT_EQ(suite_test::sgfpt_in(d.path, "suite h.suite.json --out H -q").code, 0);
  // The heat map's script comes first of the block's figures: plot wrote the others' .dat before.
  write_text(d / "H" / "g_heatmap.gp", "mine\n");
  write_text(d / "H" / "g_histograms.dat", "mine too\n");
  auto before = snapshot(d / "H");
  auto r = suite_test::sgfpt_in(d.path, "plot H -q --gnuplot /no/such/gnuplot");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("g_heatmap.gp"), std::string::npos) << r.err;  // both named
  EXPECT_NE(r.err.find("g_histograms.dat"), std::string::npos) << r.err;
  EXPECT_EQ(changes(before, snapshot(d / "H")), "");
  // An image of a format asked for is checked too.
  fs::remove(d / "H" / "g_heatmap.gp");
  fs::remove(d / "H" / "g_histograms.dat");
  write_text(d / "H" / "g_histograms.svg", "mine\n");
  before = snapshot(d / "H");
  r = suite_test::sgfpt_in(d.path, "plot H -q --format png,svg --gnuplot /no/such/gnuplot");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(changes(before, snapshot(d / "H")), "");

  const fs::path m = mc_suite(d);
  write_text(m / "compare.png", "mine\n");
  before = snapshot(m);
  r = suite_test::sgfpt_in(d.path, "compare M --baseline a -q --gnuplot /no/such/gnuplot");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("compare.png"), std::string::npos) << r.err;
  EXPECT_EQ(changes(before, snapshot(m)), "");

  for (const std::string& bad : {std::string("--fixed-point '{\"kind\":\"nope\"}' --out newpar/a/b"),
                                 std::string("--fuzzy '{\"kind\":\"nope\"}' --out newpar/a/b"),
                                 std::string("M M/a-0001 --overlay --out newpar/a/b")}) {
    SCOPED_TRACE(bad);
    r = suite_test::sgfpt_in(d.path, "plot " + bad + " -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(fs::exists(d / "newpar"));
  }
}

// The paper's figure set: a file of its own in a marked paper directory, at the name of an image
// asked for, is exit 2 before any data, script or summary.md is rewritten.
TEST(PlotSafety, PaperRefusalChangesNothing) {
  TempDir d("plot_safety_paper");
  const fs::path paper = d / "paper";
  fs::create_directories(paper / "runs");
  for (const char* m : {"affine", "soft", "fully_soft"})
    for (const char* v : {"nonadaptive", "adaptive"}) {
      const std::string name = std::string(m) + "_" + v;
      json e = json::parse(read_text(fs::path(SGFPT_SOURCE_DIR) / "experiments" / "paper" / (name + ".json")));
      e["duration"] = 0.05;
      write_text(d / (name + ".json"), e.dump());
      ASSERT_EQ(suite_test::sgfpt_in(d.path, "run " + name + ".json --out paper/runs/" + name + " -q").code, 0);
    }
  auto r = suite_test::sgfpt_in(d.path, "plot --paper paper -q --gnuplot /no/such/gnuplot");
  ASSERT_EQ(r.code, 4) << r.err;
  write_text(paper / "summary.md", "edited by sgfpt's earlier run, recorded\n");  // rewritten on success
  write_text(paper / "fig03_affine_adaptive_tracking.pdf", "mine\n");
  const auto before = snapshot(paper);
  r = suite_test::sgfpt_in(d.path, "plot --paper paper -q --format png,pdf --gnuplot /no/such/gnuplot");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(changes(before, snapshot(paper)), "");
}
