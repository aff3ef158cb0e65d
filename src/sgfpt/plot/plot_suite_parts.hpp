/// @file
/// The pieces of the suite figures (plot_suite.cpp, plot_suite_heatmap.cpp): a suite's blocks as
/// summary.csv and suite.json describe them, the drawn metrics, readable parameter names and the
/// heat map with its colour bar. Each block gets its own figure set, named `<block>_<kind>`
/// (docs/suites.md, "Figures").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot::suite_parts {

/// One block of a suite: the listed experiments, a grid or a Monte Carlo block.
struct Block {
  /// What made the block's runs.
  enum class Kind {
    experiments,  ///< the listed experiments (or a block suite.json does not list)
    grid,         ///< a grid block
    monte_carlo   ///< a Monte Carlo block
  };
  std::string name;                     ///< summary.csv's `block` value
  Kind kind = Kind::experiments;        ///< from suite.json; experiments when it does not list it
  std::vector<std::string> parameters;  ///< the block's pointers, in suite.json's order
  std::vector<std::size_t> rows;        ///< its rows of summary.csv, in file order
  std::size_t ok = 0;                   ///< of them, those with status ok
};

/// The blocks of a suite in summary.csv's order (a summary.csv without a `block` column, from
/// an older sgfpt, is one block "all" of kind experiments).
std::vector<Block> blocks_of(const Table& t, const nlohmann::json& suite);

/// A drawn metric.
struct Metric {
  std::string column;  ///< its summary.csv column, e.g. "max_abs_error_1"
  std::string title;   ///< its legend entry, e.g. "max |e_1|"
};
/// The drawn metrics: max_abs_error_1..n, then rms_error_1..n (n from the columns). Throws
/// PlotInputError naming the file when a column is missing.
std::vector<Metric> metrics_of(const Table& t);

/// Whether a row ended ok (a table without a status column: every row).
bool ok(const Table& t, const std::vector<std::string>& row);

/// Distinct values of a column over `rows`: numerically sorted when all are numbers, else in
/// file order.
std::vector<std::string> distinct(const Table& t, std::size_t col, const std::vector<std::size_t>& rows);

/// A parameter's axis label without '/': the docs' symbol for a known pointer followed by its
/// last components ("Λ (kinematics.lambda)"), else the last components alone ("noise.q[0]").
std::string parameter_label(const std::string& pointer);

/// The colour-bar settings for values in [lo, hi] (lo > 0): a log scale with a tick per decade
/// (and at 2 and 5 when it spans fewer than three) when hi / lo >= 10, else a linear one with
/// four to six ticks; cbrange and explicit labelled cbtics either way.
std::string colour_bar(double lo, double hi);

/// The heat map of a two-parameter grid block: max over the joints of max_abs_error per grid
/// point, with its data `<figure name>.dat`.
Figure heatmap(const Table& t, const Block& b, const std::string& suite);

}  // namespace sgfpt::plot::suite_parts
