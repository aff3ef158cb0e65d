// `sgfpt report DIR`: checks DIR (sgfpt's marker of a run, suite or accuracy study, and that
// kind's files) before anything is drawn or written; then figures, descriptor and provenance.
#include <sgfpt/plot/report.hpp>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/provenance.hpp>
#include <sgfpt/plot/plot.hpp>
#include <sgfpt/plot/report_internal.hpp>

namespace sgfpt::plot {
namespace fs = std::filesystem;
using nlohmann::json;

// The report's own provenance: who wrote report.md/report.html, beside what made the data.
json report_provenance() { return io::provenance(); }

namespace {

std::vector<std::string> pngs_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".png" && !name.starts_with(".") && e.is_regular_file(ec)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Draws DIR's figures as `sgfpt plot DIR` would when it holds none of them yet (only, in a suite,
// the figures of `sgfpt compare`); a directory with figures is left as it is. Returns why they
// could not be drawn, or "".
std::string draw_figures_if_none(const fs::path& dir, const std::string& gnuplot) {
  const std::vector<std::string> pngs = pngs_in(dir);
  const bool any = std::any_of(pngs.begin(), pngs.end(), [](const std::string& p) {
    return p != "compare.png" && p != "distributions.png";
  });
  if (any) return "";
  try {
    draw(dir, prepare_directory(dir), gnuplot);
    return "";
  } catch (const io::Interrupted&) {
    throw;  // the report stops: nothing of it is written
  } catch (const std::exception& e) {  // GnuplotMissing, NothingToDraw, PlotInputError, IoError
    return fmt::format("The figures were not drawn: {}", e.what());
  }
}

// The provenance a JSON file records: its `provenance` object (summary.json, suite.json,
// reference.json, and the *.provenance.json files beside stats.csv and compare.csv).
std::optional<json> provenance_of(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  json j;
  try {
    j = read_json(file);
  } catch (const PlotInputError&) {
    return std::nullopt;
  }
  if (j.is_object() && j.contains("provenance") && j["provenance"].is_object()) return j["provenance"];
  return std::nullopt;
}

DocSection provenance_section(const fs::path& dir, const std::vector<std::string>& files) {
  DocSection s{"provenance", "Provenance", {}};
  bool any = false;
  for (const std::string& f : files)
    if (const auto p = provenance_of(dir / f)) {
      s.items.push_back(DocItem::of_table(json_table(*p, "Results: provenance in " + f)));
      any = true;
    }
  if (!any) {
    std::string list;
    for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
    s.items.push_back(DocItem::paragraph("Results: not recorded (no provenance object in " + list + ")."));
  }
  const json own = report_provenance();
  if (own.is_object() && !own.empty())
    s.items.push_back(DocItem::of_table(json_table(own, "This report")));
  else
    s.items.push_back(DocItem::paragraph("This report: not recorded."));
  return s;
}

}  // namespace

ReportResult write_report(const fs::path& given, const std::string& gnuplot) {
  const fs::path dir = io::real_output_path(given);
  std::error_code ec;
  const std::optional<std::string> kind = io::marker_kind(dir);
  if (!fs::is_directory(dir, ec) || !kind || (*kind != "run" && *kind != "suite" && *kind != "accuracy"))
    throw io::OutputRefused(fmt::format(
        "{} is not a run, suite or accuracy-study directory written by sgfpt ({}); report writes "
        "only into those", given.string(),
        !fs::is_directory(dir, ec) ? std::string("no such directory")
        : kind                     ? "it is a " + *kind + " directory"
                                   : std::string("no valid sgfpt marker")));
  ReportResult result{dir / "report.md", dir / "report.html", {}};
  for (const fs::path& f : {result.markdown, result.html}) {
    const fs::file_type t = fs::symlink_status(f, ec).type();
    if (t != fs::file_type::not_found && t != fs::file_type::regular)
      throw io::OutputRefused(fmt::format("{} exists and is not a regular file; report replaces only "
                                          "its own files", f.string()));
  }
  ReportContent c = *kind == "run" ? content_run(dir) : *kind == "suite" ? content_suite(dir) : content_accuracy(dir);

  Doc doc;
  doc.title = c.title;
  doc.intro = c.intro;
  doc.intro.push_back(fmt::format("Report written by sgfpt {} (sgfpt report).", io::version()));
  // Figures first: what a reader takes in at a glance; the tables (long for a suite) after them.
  DocSection figures{"figures", "Figures", {}};
  const std::string why = draw_figures_if_none(dir, gnuplot);
  if (!why.empty()) {
    figures.items.push_back(DocItem::paragraph(why));
    result.notes.push_back(why);
  }
  const std::vector<std::string> pngs = pngs_in(dir);
  for (const std::string& p : pngs) figures.items.push_back(DocItem::figure(p));
  if (pngs.empty() && figures.items.empty()) figures.items.push_back(DocItem::paragraph("No figures."));
  doc.sections.push_back(std::move(figures));
  doc.sections.push_back({"tables", "Tables", std::move(c.tables)});

  DocSection descriptor{"descriptor", "Resolved descriptor", {}};
  if (fs::is_regular_file(dir / c.descriptor, ec))
    descriptor.items.push_back(DocItem::code(c.descriptor, read_text(dir / c.descriptor)));
  else
    descriptor.items.push_back(DocItem::paragraph(c.descriptor + ": not in this directory."));
  doc.sections.push_back(std::move(descriptor));
  doc.sections.push_back(provenance_section(dir, c.provenance_files));

  // Both rendered before either is written: a figure that cannot be read changes nothing.
  const std::string md = render_markdown(doc), html = render_html(doc, dir);
  io::write_file_atomically(result.markdown, md);
  io::write_file_atomically(result.html, html);
  return result;
}

}  // namespace sgfpt::plot
