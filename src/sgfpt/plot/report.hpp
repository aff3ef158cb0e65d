/// @file
/// `sgfpt report DIR` (issue 17): report.md and a self-contained report.html for a run, a suite or
/// an accuracy study that sgfpt wrote: what the directory is, its tables (as the CSV files hold
/// them), its figures (drawn first when it has none), its resolved descriptor and the provenance
/// its JSON files record.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sgfpt::plot {

/// What write_report did.
struct ReportResult {
  std::filesystem::path markdown;  ///< DIR/report.md
  std::filesystem::path html;      ///< DIR/report.html
  std::vector<std::string> notes;        ///< what could not be shown (e.g. gnuplot missing)
};

/// Writes DIR/report.md and DIR/report.html, each through a temporary name and a rename. DIR
/// must be a directory marked run, suite or accuracy holding that kind's files; otherwise
/// throws io::OutputRefused or PlotInputError before anything is written. When DIR holds no
/// figure yet (a suite: none but sgfpt compare's), they are drawn first as `sgfpt plot DIR` draws
/// them (`gnuplot` as for --gnuplot); figures that cannot be drawn become a note, not an error.
ReportResult write_report(const std::filesystem::path& dir, const std::string& gnuplot);

/// The report's own provenance (which sgfpt, build, machine and command wrote it).
nlohmann::json report_provenance();

}  // namespace sgfpt::plot
