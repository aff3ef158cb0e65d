// End-to-end tests of `sgfpt report DIR` (issue 17): for a small run, suite (with compare.csv) and
// accuracy study made by the CLI, report.md and report.html exist; the HTML's structural tags are
// balanced; its tables carry the CSV files' headers and row counts; every figure it names is a
// PNG in DIR and every embedded image decodes to a PNG; the descriptor is there verbatim; nothing
// refers to the network; text from files is escaped; other directories are refused with nothing
// written; a second call replaces the files by a rename.
#include <sys/stat.h>

#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "report_test_util.hpp"
#include "suite_test_util.hpp"

namespace {
namespace fs = std::filesystem;
using cli_test::quoted;
using cli_test::slurp;
using nlohmann::json;

using report_test::kPngSignature;

using suite_test::have_gnuplot;

// The files of a directory (names), to see that nothing was written.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

// The properties every report has, whatever the directory.
void expect_well_formed(const fs::path& dir, const std::string& descriptor) {
  ASSERT_TRUE(fs::is_regular_file(dir / "report.md"));
  ASSERT_TRUE(fs::is_regular_file(dir / "report.html"));
  const std::string html = slurp(dir / "report.html"), md = slurp(dir / "report.md");
  EXPECT_EQ(report_test::unbalanced(html), "");
  EXPECT_TRUE(html.starts_with("<!DOCTYPE html>"));
  for (const std::string& text : {html, md}) {
    EXPECT_EQ(text.find("http://"), std::string::npos);
    EXPECT_EQ(text.find("https://"), std::string::npos);
  }
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // Every figure: named, in DIR, embedded as a decodable PNG; report.md names the same files.
  const auto figures = report_test::figures(html);
  size_t images = 0;
  for (size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1)) ++images;
  EXPECT_EQ(figures.size(), images);
  std::set<std::string> md_refs;
  const std::regex md_image(R"(!\[[^\]]*\]\(([^)]*)\))");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), md_image); it != std::sregex_iterator(); ++it)
    md_refs.insert((*it)[1]);
  std::set<std::string> html_refs;
  for (const auto& f : figures) {
    html_refs.insert(f.file);
    EXPECT_TRUE(fs::is_regular_file(dir / f.file)) << f.file;
    const std::string png = report_test::decode_base64(f.base64);
    EXPECT_TRUE(png.starts_with(kPngSignature)) << f.file;
    EXPECT_EQ(png, slurp(dir / f.file)) << f.file << " embedded differs from the file";
  }
  EXPECT_EQ(md_refs, html_refs);
  for (const std::string& f : md_refs) EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  // The descriptor, verbatim, in a collapsible block.
  const auto d = report_test::details(html);
  ASSERT_TRUE(d.count(descriptor)) << descriptor;
  EXPECT_EQ(d.at(descriptor), slurp(dir / descriptor));
  EXPECT_NE(html.find("<section id=\"provenance\">"), std::string::npos);
}

// The tables of `html` whose caption starts with `prefix`.
std::vector<report_test::HtmlTable> tables_named(const std::string& html, const std::string& prefix) {
  std::vector<report_test::HtmlTable> out;
  for (auto& t : report_test::tables(html))
    if (t.caption.starts_with(prefix)) out.push_back(std::move(t));
  return out;
}

// The provenance section: the results' own object(s) and the report's, both as tables that name
// the sgfpt version and git revision.
void expect_provenance(const fs::path& dir) {
  const std::string html = slurp(dir / "report.html");
  for (const char* prefix : {"Results: provenance in ", "This report"}) {
    const auto t = tables_named(html, prefix);
    ASSERT_FALSE(t.empty()) << prefix;
    std::set<std::string> keys;
    for (const auto& row : t.front().cells) keys.insert(row.front());
    EXPECT_TRUE(keys.count("sgfpt_version")) << prefix;
    EXPECT_TRUE(keys.count("git_revision")) << prefix;
  }
}

// A CSV shown per block: one table per block, the file's header, and its rows all there.
void expect_csv_per_block(const fs::path& dir, const std::string& file) {
  const std::string html = slurp(dir / "report.html");
  const auto csv = suite_test::read_text(dir / file);
  std::istringstream in(csv);
  std::string header_line, line;
  std::getline(in, header_line);
  std::map<std::string, size_t> rows;  // per block
  while (std::getline(in, line)) ++rows[line.substr(0, line.find(','))];
  const auto tables = tables_named(html, file + ", block ");
  ASSERT_EQ(tables.size(), rows.size()) << file;
  size_t shown = 0;
  for (const auto& t : tables) {
    std::string joined;
    for (const std::string& h : t.header) joined += (joined.empty() ? "" : ",") + h;
    EXPECT_EQ(joined, header_line) << t.caption;
    const std::string block = t.caption.substr((file + ", block ").size());
    EXPECT_EQ(t.rows, rows[block]) << t.caption;
    for (const auto& r : t.cells) EXPECT_EQ(r.front(), block);
    shown += t.rows;
  }
  EXPECT_GT(shown, 0u);
}

class ReportTest : public cli_test::ScratchTest {
 protected:
  fs::path run(const std::string& name, const json& edit = json::object()) {
    json e = json::parse(slurp(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/affine_adaptive.json"));
    e["duration"] = 0.5;
    e["metrics"]["from"] = 0.1;
    e.merge_patch(edit);
    write(name + ".json", e.dump(2));
    const auto r = sgfpt("run " + quoted(dir_ / (name + ".json")) + " --out " + quoted(dir_ / name) + " -q");
    EXPECT_EQ(r.status, 0) << r.err;
    return dir_ / name;
  }
  fs::path suite() {  // two paired Monte Carlo blocks and a listed experiment
    std::string none = suite_test::quick_base(0.6, 100), sgfpt_base = none;
    const std::string adaptive = R"({"kind": "sgfpt", "A": -8.0, "tuner": {"kind": "forgetting_buffer"}})";
    none.replace(none.find(adaptive), adaptive.size(), R"({"kind": "none"})");
    const std::string params = R"("samples": 3, "seed": 5, "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}})";
    write("s.suite.json", R"({"name": "rep", "experiments": [)" + suite_test::quick_base(0.6, 100) +
                              R"(], "monte_carlo": [{"name": "none", "base": )" + none + ", " + params +
                              R"(}, {"name": "sgfpt", "base": )" + sgfpt_base + ", " + params + "}]}");
    const auto r = sgfpt("suite " + quoted(dir_ / "s.suite.json") + " --out " + quoted(dir_ / "suite") + " -q");
    EXPECT_EQ(r.status, 0) << r.err;
    return dir_ / "suite";
  }
  fs::path study() {
    json e = json::parse(suite_test::quick_base(0.4, 100));
    e["controller"]["period"] = 0.02;
    e["integrator"] = {{"kind", "euler"}, {"step", 1e-3}};
    const json s = {{"name", "rep_study"}, {"experiment", e},
                    {"candidates", {{{"kind", "euler"}, {"steps", {2e-3, 1e-3, 5e-4}}},
                                    {{"kind", "rk4"}, {"steps", {2e-2, 1e-2}}}}}};
    write("a.accuracy.json", s.dump(2));
    const auto r = sgfpt("accuracy " + quoted(dir_ / "a.accuracy.json") + " --out " + quoted(dir_ / "acc") + " -q");
    EXPECT_EQ(r.status, 0) << r.err;
    return dir_ / "acc";
  }
  void report(const fs::path& dir, const std::string& extra = "") {
    const auto r = sgfpt("report " + quoted(dir) + " -q " + extra);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
  }
};

TEST_F(ReportTest, RunReportHasStatusMetricsFiguresDescriptor) {
  const fs::path r = run("run");
  report(r);
  expect_well_formed(r, "experiment.json");
  expect_provenance(r);
  const std::string html = slurp(r / "report.html");
  const json summary = json::parse(slurp(r / "summary.json"));
  const auto metrics = tables_named(html, "Metrics");
  ASSERT_EQ(metrics.size(), 1u);
  size_t arrays = 0;
  for (const auto& [k, v] : summary["metrics"].items()) arrays += v.is_array();
  EXPECT_EQ(metrics[0].rows, arrays);
  for (const auto& row : metrics[0].cells) {  // every value as summary.json holds it
    const json& values = summary["metrics"][row.at(0)];
    ASSERT_EQ(row.size(), values.size() + 1) << row.at(0);
    for (size_t j = 0; j < values.size(); ++j) EXPECT_EQ(std::stod(row[j + 1]), values[j].get<double>());
  }
  const auto status = tables_named(html, "Status");
  ASSERT_EQ(status.size(), 1u);
  EXPECT_NE(std::find(status[0].cells.begin(), status[0].cells.end(),
                      std::vector<std::string>{"status", summary["status"].get<std::string>()}),
            status[0].cells.end());
  if (have_gnuplot()) {  // the run had no figures: they were drawn, and are all in the report
    size_t pngs = 0;
    for (const auto& e : fs::directory_iterator(r)) pngs += e.path().extension() == ".png";
    EXPECT_GT(pngs, 0u);
    EXPECT_EQ(report_test::figures(html).size(), pngs);
    // Figures there already are left as they are: a second report draws nothing.
    std::map<std::string, ino_t> inodes;
    struct stat st {};
    for (const auto& e : fs::directory_iterator(r))
      if (::stat(e.path().c_str(), &st) == 0) inodes[e.path().filename().string()] = st.st_ino;
    report(r);
    for (const auto& [name, ino] : inodes)
      if (!name.starts_with("report.")) {
        ASSERT_EQ(::stat((r / name).c_str(), &st), 0) << name;
        EXPECT_EQ(st.st_ino, ino) << name << " was rewritten";
      }
  }
}

TEST_F(ReportTest, SuiteReportHasStatsCompareAndStatusCounts) {
  const fs::path s = suite();
  const auto c = sgfpt("compare " + quoted(s) + " --baseline none -q");
  ASSERT_TRUE(c.status == 0 || c.status == 4) << c.err;
  ASSERT_TRUE(fs::is_regular_file(s / "compare.csv"));
  report(s);
  expect_well_formed(s, "suite.json");
  expect_provenance(s);
  expect_csv_per_block(s, "stats.csv");
  expect_csv_per_block(s, "compare.csv");
  const auto counts = tables_named(slurp(s / "report.html"), "Run statuses");
  ASSERT_EQ(counts.size(), 1u);
  const auto summary = suite_test::read_text(s / "summary.csv");
  const size_t runs = static_cast<size_t>(std::count(summary.begin(), summary.end(), '\n')) - 1;
  ASSERT_FALSE(counts[0].cells.empty());
  EXPECT_EQ(counts[0].cells.back().at(0), "all");
  EXPECT_EQ(counts[0].cells.back().at(1), std::to_string(runs));
  if (have_gnuplot()) {  // compare's figures were there, plot's were drawn as well
    EXPECT_GT(report_test::figures(slurp(s / "report.html")).size(), 2u);
  }
}

TEST_F(ReportTest, AccuracyReportHasItsTables) {
  const fs::path a = study();
  report(a);
  expect_well_formed(a, "study.json");
  expect_provenance(a);
  const std::string html = slurp(a / "report.html");
  for (const std::string f : {"accuracy.csv", "orders.csv"}) {
    const auto t = tables_named(html, f);
    ASSERT_EQ(t.size(), 1u) << f;
    const std::string csv = slurp(a / f);
    std::string joined;
    for (const std::string& h : t[0].header) joined += (joined.empty() ? "" : ",") + h;
    EXPECT_EQ(joined, csv.substr(0, csv.find('\n'))) << f;
    EXPECT_EQ(t[0].rows, static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1) << f;
  }
}

TEST_F(ReportTest, TextFromFilesIsEscaped) {
  const std::string hostile = "<script>alert('x')</script> & <img src=x onerror=alert(1)>";
  const fs::path r = run("hostile", {{"name", hostile}, {"description", hostile}});
  report(r, "--gnuplot /no/such/gnuplot");
  const std::string html = slurp(r / "report.html"), md = slurp(r / "report.md");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"), std::string::npos);
  // In report.md, outside the descriptor's code fence (literal text there), no raw tag.
  const size_t fence = md.find("```json\n"), fence_end = md.find("\n```\n", fence);
  ASSERT_NE(fence, std::string::npos);
  EXPECT_NE(md.substr(fence, fence_end - fence).find(hostile), std::string::npos);  // verbatim in the fence
  const std::string prose = md.substr(0, fence) + md.substr(fence_end);
  EXPECT_EQ(prose.find("<script"), std::string::npos);
  EXPECT_EQ(prose.find("<img"), std::string::npos);
  EXPECT_NE(prose.find("&lt;script&gt;"), std::string::npos);
  EXPECT_EQ(report_test::unbalanced(html), "");
  EXPECT_NE(html.find("<title>Run " + std::string("&lt;script&gt;")), std::string::npos);
}

TEST_F(ReportTest, MissingGnuplotIsSaidAndTheReportWritten) {
  const fs::path r = run("run");
  const auto out = sgfpt("report " + quoted(r) + " --gnuplot /no/such/gnuplot");
  ASSERT_EQ(out.status, 0) << out.err;
  EXPECT_NE(out.err.find("gnuplot"), std::string::npos);
  const std::string html = slurp(r / "report.html");
  EXPECT_NE(html.find("The figures were not drawn"), std::string::npos);
  EXPECT_TRUE(report_test::figures(html).empty());
  EXPECT_EQ(report_test::unbalanced(html), "");
}

TEST_F(ReportTest, OtherDirectoriesAreRefusedWithNothingWritten) {
  fs::create_directories(dir_ / "plain");
  write("plain/notes.txt", "mine");
  // An sgfpt directory of another kind, and a run marker without a run's files.
  fs::create_directories(dir_ / "plotdir");
  write("plotdir/.sgfpt-output.json", R"({"sgfpt_output": "plot", "version": "0"})");
  fs::create_directories(dir_ / "halfrun");
  write("halfrun/.sgfpt-output.json", R"({"sgfpt_output": "run", "version": "0"})");
  write("halfrun/experiment.json", "{}");
  for (const std::string d : {"plain", "plotdir", "halfrun", "absent"}) {
    const bool exists = fs::exists(dir_ / d);
    const auto before = exists ? listing(dir_ / d) : std::set<std::string>{};
    const auto r = sgfpt("report " + quoted(dir_ / d));
    EXPECT_EQ(r.status, 2) << d << ": " << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << d;
    EXPECT_EQ(exists ? listing(dir_ / d) : std::set<std::string>{}, before) << d;
    EXPECT_EQ(fs::exists(dir_ / d), exists);
  }
}

TEST_F(ReportTest, SecondCallReplacesTheFilesByARename) {
  const fs::path a = study();
  report(a);
  struct stat first_html {}, first_md {};
  ASSERT_EQ(::stat((a / "report.html").c_str(), &first_html), 0);
  ASSERT_EQ(::stat((a / "report.md").c_str(), &first_md), 0);
  const std::string before = slurp(a / "report.md");
  // A link to the old file keeps the old content: the new one is a new file renamed in place.
  fs::create_hard_link(a / "report.html", dir_ / "old.html");
  report(a);
  struct stat second_html {}, second_md {};
  ASSERT_EQ(::stat((a / "report.html").c_str(), &second_html), 0);
  ASSERT_EQ(::stat((a / "report.md").c_str(), &second_md), 0);
  EXPECT_NE(first_html.st_ino, second_html.st_ino);
  EXPECT_NE(first_md.st_ino, second_md.st_ino);
  // The same report, but for the report's own start time (each `sgfpt report` is a process of
  // its own, and the two may straddle a second).
  const auto without_start_time = [](const std::string& text) {
    std::string out, line;
    std::istringstream in(text);
    while (std::getline(in, line))
      if (line.find("| start_time |") == std::string::npos) out += line + "\n";
    return out;
  };
  EXPECT_EQ(without_start_time(slurp(a / "report.md")), without_start_time(before));
  EXPECT_EQ(report_test::unbalanced(slurp(dir_ / "old.html")), "");
  for (const auto& e : fs::directory_iterator(a))
    EXPECT_FALSE(e.path().filename().string().starts_with(".report")) << e.path();
}

}  // namespace
