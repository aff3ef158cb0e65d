/// @file
/// The paper's figure set (docs/model.md §11, issue 5): `sgfpt plot --paper DIR` turns the six paper runs in
/// DIR (`DIR/runs/<name>/` from the paper suite, or `DIR/<name>/`) into DIR/figNN_*.png named after
/// the paper's figure numbers, `DIR/data/<name>.csv` (every 10th row, what the figures read, small
/// enough to commit) and DIR/summary.md (the table of tracking errors).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {

/// The paper's six runs (docs/model.md §11), by their directory names, in the order of the paper's figures.
inline constexpr const char* kPaperRuns[] = {"affine_nonadaptive",     "affine_adaptive",
                                             "soft_nonadaptive",       "soft_adaptive",
                                             "fully_soft_nonadaptive", "fully_soft_adaptive"};

/// What `sgfpt plot --paper` draws: the figures, the table of tracking errors and the files
/// written beside them.
struct PaperSet {
  std::vector<Figure> figures;  ///< fig01_fixed_points ... fig14_fully_soft_adaptive_tuning
  std::string table;            ///< the Markdown table also written to DIR/summary.md
  /// data/fig01_sigmoid.json, data/RUN.csv (what the figures read) and summary.md, relative
  /// to DIR (data/ is to be created first).
  std::vector<DataFile> files;
};

/// The figure set in memory (nothing is written): `files` are to be written into DIR, then the
/// figures drawn by draw(dir, figures, ...). Throws PlotInputError when a run is missing.
PaperSet prepare_paper(const std::filesystem::path& dir);

}  // namespace sgfpt::plot
