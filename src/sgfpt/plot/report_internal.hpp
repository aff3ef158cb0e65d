/// @file
/// The parts of `sgfpt report` (report.cpp): what each kind of directory contributes. Each
/// content_* function reads the files the kind must hold and throws PlotInputError when one is
/// missing or malformed, before anything is drawn or written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/report_doc_internal.hpp>

namespace sgfpt::plot {

/// What a directory's kind gives the report besides its figures.
struct ReportContent {
  std::string title;
  std::vector<std::string> intro;
  std::vector<DocItem> tables;
  std::string descriptor;                 ///< the resolved descriptor's file name in DIR
  std::vector<std::string> provenance_files;  ///< DIR's JSON files that may hold `provenance`
};

/// At most this many bytes of one PNG are embedded into report.html, and of all together (the
/// HTML holds them in base64, 4/3 as many): a bigger file is named with why, not read.
inline constexpr std::uintmax_t kMaxFigureBytes = std::uintmax_t{50} << 20;    ///< 50 MiB
inline constexpr std::uintmax_t kMaxFiguresBytes = std::uintmax_t{200} << 20;  ///< 200 MiB

/// A PNG file of the report's directory and why it is not embedded ("" when it is).
struct FigureFile {
  std::string name;
  std::string not_embedded;
};

/// DIR's `*.png` entries (not hidden) in name order, each judged from its metadata before
/// anything is read: embedded when it is a regular file in DIR (a symbolic link only to one in
/// DIR) of at most `per_image` bytes and the embedded ones stay within `total` bytes together.
std::vector<FigureFile> figure_files(const std::filesystem::path& dir, std::uintmax_t per_image = kMaxFigureBytes,
                                     std::uintmax_t total = kMaxFiguresBytes);

ReportContent content_run(const std::filesystem::path& dir);
ReportContent content_suite(const std::filesystem::path& dir);
ReportContent content_accuracy(const std::filesystem::path& dir);

/// A CSV table as a document table, every field as written; only the rows `keep` accepts.
DocTable csv_table(const Table& t, const std::string& caption,
                   const std::function<bool(const std::vector<std::string>&)>& keep = {});
/// Rows "key | value" of a JSON object, nested objects flattened to "a/b", arrays and numbers
/// as JSON writes them (strings without their quotes); `skip` keys of the top level left out.
DocTable json_table(const nlohmann::json& object, const std::string& caption,
                    const std::vector<std::string>& skip = {});

}  // namespace sgfpt::plot
