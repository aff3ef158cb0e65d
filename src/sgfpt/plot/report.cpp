// `sgfpt report DIR`: checks DIR (sgfpt's marker of a run, suite or accuracy study, and that
// kind's files) before anything is drawn or written; then figures, descriptor and provenance.
#include <sgfpt/plot/report.hpp>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/provenance.hpp>
#include <sgfpt/io/suite_files.hpp>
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

// "50 MiB" for a whole number of MiB, else bytes.
std::string size_text(std::uintmax_t bytes) {
  constexpr std::uintmax_t mib = std::uintmax_t{1} << 20;
  return bytes % mib == 0 ? fmt::format("{} MiB", bytes / mib) : fmt::format("{} bytes", bytes);
}

const char* kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::fifo: return "a FIFO (named pipe)";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

// Why `dir/name` cannot be embedded from its metadata alone, or "" (then `size` is its size).
std::string unembeddable(const fs::path& dir, const std::string& name, std::uintmax_t& size) {
  const fs::path p = dir / name;
  std::error_code ec;
  if (fs::symlink_status(p, ec).type() == fs::file_type::symlink) {
    const fs::path target = fs::canonical(p, ec);
    if (ec) return "it is a symbolic link to nothing readable (" + ec.message() + ")";
    const fs::path rel = target.lexically_relative(fs::canonical(dir, ec));
    if (rel.empty() || *rel.begin() == "..")
      return "it is a symbolic link to " + target.string() + ", outside the directory";
  }
  const fs::file_status st = fs::status(p, ec);
  if (ec) return "it cannot be examined (" + ec.message() + ")";
  if (st.type() != fs::file_type::regular) return std::string("it is ") + kind_of(st.type());
  size = fs::file_size(p, ec);
  if (ec) return "it cannot be examined (" + ec.message() + ")";
  return "";
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<FigureFile> figure_files(const fs::path& dir, std::uintmax_t per_image, std::uintmax_t total) {
  std::vector<FigureFile> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".png" && !name.starts_with(".")) out.push_back({name, ""});
  }
  std::sort(out.begin(), out.end(), [](const FigureFile& a, const FigureFile& b) { return a.name < b.name; });
  std::uintmax_t embedded = 0;
  for (FigureFile& f : out) {
    std::uintmax_t size = 0;
    std::string why = unembeddable(dir, f.name, size);
    if (why.empty() && size > per_image)
      why = fmt::format("it is {} bytes, above the limit of {} per image", size, size_text(per_image));
    else if (why.empty() && size > total - embedded)
      why = fmt::format("it is {} bytes and the figures embedded before it {} bytes: together above the "
                        "limit of {} for all figures", size, embedded, size_text(total));
    if (why.empty()) embedded += size;
    else f.not_embedded = f.name + ": not embedded: " + why;
  }
  return out;
}

namespace {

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
  // Report reads what DIR holds (every PNG in it) and writes beside it: only sgfpt's files.
  io::require_only_sgfpt_files(dir, "report writes only into a directory that holds nothing but what sgfpt wrote");
  ReportResult result{dir / io::suite_files::kReportMarkdown, dir / io::suite_files::kReportHtml, {}};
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
  const std::vector<FigureFile> pngs = figure_files(dir);
  for (const FigureFile& f : pngs) {
    if (f.not_embedded.empty()) {
      figures.items.push_back(DocItem::figure(f.name));
    } else {  // in its place, in both renderings; and on stderr
      figures.items.push_back(DocItem::paragraph(f.not_embedded));
      result.notes.push_back(f.not_embedded);
    }
  }
  if (figures.items.empty()) figures.items.push_back(DocItem::paragraph("No figures."));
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
