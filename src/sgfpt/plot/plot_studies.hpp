/// @file
/// Figures of studies that collect many runs: a suite (summary.csv + suite.json) and an accuracy
/// study (accuracy.csv). They write small .dat files (CSV) beside summary.csv / accuracy.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {

/// The shape of a suite, detected from its files: a Monte Carlo study when suite.json has a
/// non-empty "monte_carlo" entry; a grid when summary.csv has exactly two varied columns with 2..25 distinct
/// values each; otherwise a list.
enum class SuiteShape { list, grid, monte_carlo };

/// The columns of summary.csv that are not varied pointers.
bool is_metric_column(const std::string& name);
/// The shape of the suite with this summary.csv and suite.json (see SuiteShape).
SuiteShape suite_shape(const Table& summary, const nlohmann::json& suite);

/// Whether dir holds a suite's output: summary.csv and suite.json.
bool is_suite_dir(const std::filesystem::path& dir);
/// metrics.png (bars: errors and wall time per run), heatmap.png (max error over the grid) or
/// histograms.png (the distribution of the errors); writes the .dat each reads.
std::vector<Figure> suite_figures(const std::filesystem::path& dir);

/// Whether dir holds an accuracy study's output: accuracy.csv.
bool is_accuracy_dir(const std::filesystem::path& dir);
/// work_precision.png: error versus wall time and versus right-hand-side evaluations, log-log,
/// one line per integrator (and per mode when there are several).
std::vector<Figure> accuracy_figures(const std::filesystem::path& dir);

/// `sgfpt accuracy`'s figures: draws accuracy_figures(staged) in the staged directory of a study
/// being written to `out` (`gnuplot` as for `sgfpt plot --gnuplot`). A figure that cannot be
/// drawn is not fatal: returns its message (empty when drawn), for accuracy::write_study.
std::string draw_accuracy_figures(const std::filesystem::path& staged,
                                  const std::filesystem::path& out, const std::string& gnuplot,
                                  const std::vector<std::string>& formats = {"png"});

}  // namespace sgfpt::plot
