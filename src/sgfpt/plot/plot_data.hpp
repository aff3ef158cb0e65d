/// @file
/// Reading the data `sgfpt plot` draws: small CSV tables (summary.csv, accuracy.csv), JSON files,
/// and a downsampled copy of a series for committing.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace sgfpt::plot {

/// A CSV file with a header line, RFC 4180 as io/csv.hpp writes it: a double-quoted field may hold
/// commas, line breaks and quotes ("" is a quote).
struct Table {
  std::vector<std::string> header;  ///< the header line's column names
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header

  /// Index of a column, or nothing.
  std::optional<std::size_t> column(const std::string& name) const;
  /// Index of a column; throws PlotInputError naming the file when it is missing.
  std::size_t require(const std::string& name) const;
  std::string file;  ///< for messages
};

/// Throws PlotInputError (unreadable, no header, a row with the wrong field count, a quoted field
/// left open).
Table read_table(const std::filesystem::path& file);

/// The header record of a CSV file (reads no further). Throws PlotInputError.
std::vector<std::string> read_header(const std::filesystem::path& file);

/// Whether a CSV file has a data row after its header (reads no further than that row).
bool has_data_row(const std::filesystem::path& file);

/// The first and last value of the first column (t) of a CSV file's data rows: the time span a
/// time-axis figure of it draws. Nothing when it has no data row or those values are not numbers.
std::optional<std::pair<double, double>> time_span(const std::filesystem::path& file);
/// time_span of CSV text held in memory (`file` names it in messages).
std::optional<std::pair<double, double>> time_span_of_text(const std::string& csv,
                                                           const std::filesystem::path& file);

/// A field as a number: nothing when empty, "null", not a number or not finite.
std::optional<double> to_number(const std::string& field);

/// Throws PlotInputError (unreadable or invalid JSON).
nlohmann::json read_json(const std::filesystem::path& file);

/// Writes the header and every `every`-th data row of a CSV file (rows 0, every, 2 every, ...)
/// plus the last row, atomically. Throws PlotInputError / IoError.
void downsample_csv(const std::filesystem::path& from, const std::filesystem::path& to,
                    std::size_t every);
/// The text downsample_csv writes. Throws PlotInputError.
std::string downsampled_csv(const std::filesystem::path& from, std::size_t every);

}  // namespace sgfpt::plot
