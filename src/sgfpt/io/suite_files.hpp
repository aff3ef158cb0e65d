/// @file
/// The names sgfpt writes into a suite directory beside its run directories, in one place: the
/// writers (suite, compare, report, plot) use them, and a suite refuses a run id that is one of
/// them (suite.cpp, is_reserved_run_id), since that run's directory would take the file's place.
/// Hidden names (the marker, temporaries) need no entry: a run id never starts with a dot.
#pragma once

#include <array>
#include <string_view>

namespace sgfpt::io::suite_files {

inline constexpr const char* kSuite = "suite.json";    ///< the resolved suite
inline constexpr const char* kInputs = "inputs";       ///< the copies of the input files
inline constexpr const char* kSummary = "summary.csv";  ///< one row per run
inline constexpr const char* kStats = "stats.csv";      ///< the blocks' statistics
inline constexpr const char* kCompare = "compare.csv";  ///< sgfpt compare
inline constexpr const char* kReportMarkdown = "report.md";  ///< sgfpt report (runs and studies too)
inline constexpr const char* kReportHtml = "report.html";  ///< sgfpt report, self-contained

/// Every fixed name above.
inline constexpr std::array<std::string_view, 7> kNames = {kSuite,   kInputs,         kSummary,   kStats,
                                                           kCompare, kReportMarkdown, kReportHtml};

/// The endings of the files named after a figure (sgfpt plot's `<block>_<kind>`, sgfpt compare's
/// `compare` and `distributions`): its data, its gnuplot script and its images in every format.
inline constexpr std::array<std::string_view, 5> kFigureEndings = {".dat", ".gp", ".png", ".svg", ".pdf"};

/// The ending of a CSV file's provenance sidecar ("stats.csv" -> "stats.provenance.json").
inline constexpr std::string_view kProvenanceEnding = ".provenance.json";

/// Whether `name` is, or may be, a file sgfpt writes into a suite directory.
constexpr bool is_suite_file_name(std::string_view name) {
  for (std::string_view n : kNames)
    if (name == n) return true;
  for (std::string_view e : kFigureEndings)
    if (name.ends_with(e)) return true;
  return name.ends_with(kProvenanceEnding);
}

}  // namespace sgfpt::io::suite_files
