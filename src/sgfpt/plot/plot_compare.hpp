/// @file
/// `sgfpt compare` (docs/suites.md, "Statistics"): paired comparison of a suite's blocks with a
/// baseline block, sample by sample (the same sample index), from DIR/summary.csv: per block,
/// metric and joint the median ratio block/baseline with its bootstrap interval, the fraction of
/// samples in which the block is smaller, the Wilcoxon signed-rank test; and two figures: the
/// paired scatter and the per-block distributions (plot_compare_figures.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {

/// What compare_suite computes: the text of compare.csv and the figures (each one's data read by
/// its script as `<name>.dat`).
struct Comparison {
  std::string csv;   ///< compare.csv
  Figure figure;     ///< the paired scatter: a log-log panel per metric with the diagonal
  std::string data;  ///< <figure.name>.dat
  Figure distributions;            ///< box plots per block and joint, a panel per metric
  std::string distributions_data;  ///< <distributions.name>.dat
  std::size_t drawable = 0;  ///< points with both values > 0 (none: nothing to draw)
  /// Blocks sharing sample indices with the baseline but not its sampled values (left out),
  /// each with its first difference.
  std::vector<std::string> unpaired;
};

/// Compares every block that shares sample indices with `baseline` in DIR/summary.csv and, at each
/// shared index, its sampled values (every varied-pointer column equal), for `metric`
/// (a metric name such as "max_abs_error"; empty: every metric). The figures are named `figure`
/// and `distributions`. Throws PlotInputError (no block/sample columns, no such block or metric, no paired block).
Comparison compare_suite(const std::filesystem::path& dir, const std::string& baseline,
                         const std::string& metric, const std::string& figure,
                         const std::string& distributions);

/// The bootstrap seed of a compare.csv row: FNV-1a (64 bit) of
/// "compare,<block>,<baseline>,<metric>,<joint>".
std::uint64_t compare_seed(const std::string& block, const std::string& baseline,
                           const std::string& metric, std::size_t joint);

}  // namespace sgfpt::plot
