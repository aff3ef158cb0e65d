/// @file
/// The figures of `sgfpt compare` (plot_compare.hpp; docs/suites.md, "sgfpt compare"): the paired
/// scatter, one log-log panel per metric with the diagonal, and the per-block distributions, one
/// panel of box plots per metric. compare_suite decides what is paired; this file draws it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot::compare_parts {

/// A metric column "<metric>_<joint>" of summary.csv.
struct MetricColumn {
  std::size_t col;     ///< its index in the header
  std::string metric;  ///< the metric's name, e.g. "max_abs_error"
  std::size_t joint;   ///< the joint, 1-based
};

/// Every metric column of a summary.csv table, in header order (a column "<name>_<digits>" that is
/// not a varied pointer).
std::vector<MetricColumn> metric_columns(const Table& t);

/// The distinct metric names of `columns`, in order of first appearance.
std::vector<std::string> metric_names(const std::vector<MetricColumn>& columns);

/// A metric's panel title: its name and unit, e.g. "iae (rad·s)"; the name alone for a metric
/// whose unit is not known here.
std::string metric_title(const std::string& metric);

/// One drawn series of the scatter: the points of a block, metric and joint (index `index` of
/// the .dat file, "baseline value,block value" rows, all > 0).
struct ScatterSeries {
  std::size_t block;   ///< index into the paired blocks
  std::size_t metric;  ///< index into the metric names
  std::size_t joint;   ///< 1-based
  std::size_t index;   ///< the data block of NAME.dat
  double low;          ///< the smallest value, baseline's or block's
  double high;         ///< the largest
};

/// The scatter figure NAME: a panel per metric (log-log, equal ranges, the diagonal y = x), the
/// colour of a series by joint when one block is compared, else by block, its point type by
/// joint; one legend below the panels.
Figure scatter_figure(const std::string& name, const std::string& baseline,
                      const std::vector<std::string>& blocks, const std::vector<std::string>& metrics,
                      const std::vector<ScatterSeries>& series);

/// The distributions figure and the data its script reads.
struct Distributions {
  Figure figure;     ///< NAME.gp's body
  std::string data;  ///< NAME.dat
};
/// The distributions figure NAME and its data (NAME.dat): for each metric of `metrics`, a panel
/// (log y) with one box plot per block of `blocks` (x axis) and joint (side by side) over the
/// block's runs with status ok and a value: box q25…q75 with the median, whiskers at the 5th and
/// 95th percentiles, min and max as circles (type-7 quantiles, stats::quantile_sorted, as
/// stats.csv's). `rows` are each block's row indices in `t`; a joint's colour is parts::colour.
/// NAME.dat has a data block per (metric, joint) drawn, rows
/// "block_index,joint,x,n,min,p05,q25,median,q75,p95,max" for blocks with n >= 1. `title` is
/// the figure's (empty: compare's, which says what the boxes are); the suite's box plots of a
/// Monte Carlo block reuse this with that block alone.
Distributions distributions(const Table& t, std::size_t status_col, const std::vector<std::string>& blocks,
                            const std::vector<std::vector<std::size_t>>& rows,
                            const std::vector<MetricColumn>& metrics, const std::string& name,
                            const std::string& title = "");

}  // namespace sgfpt::plot::compare_parts
