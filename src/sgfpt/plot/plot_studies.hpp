/// @file
/// Figures of studies that collect many runs: a suite (summary.csv + suite.json) and an accuracy
/// study (accuracy.csv), a tune (history.csv). They write small .dat files (CSV) beside summary.csv / accuracy.csv.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {

/// The columns of summary.csv that are not varied pointers.
bool is_metric_column(const std::string& name);

/// Whether dir holds a suite's output: summary.csv and suite.json.
bool is_suite_dir(const std::filesystem::path& dir);
/// One figure set per block of the suite, each named `<block>_<kind>` (docs/suites.md,
/// "Figures"): `_metrics` (errors per run) for the listed experiments and grids, `_histograms`
/// for grids and Monte Carlo blocks, `_boxplots` for Monte Carlo blocks, `_heatmap` for grids of
/// two parameters; writes the .dat each reads. A block without any metric value gets none.
std::vector<Figure> suite_figures(const std::filesystem::path& dir);

/// Whether dir holds an accuracy study's output: accuracy.csv.
bool is_accuracy_dir(const std::filesystem::path& dir);
/// work_precision.png: error versus wall time and versus right-hand-side evaluations, log-log,
/// one line per integrator (and per mode when there are several), the reference's accuracy per
/// mode (reference.json's self-convergence) as a horizontal line, order-1 and order-4 slope
/// guides on the evaluations panel, one compact legend below the panels.
std::vector<Figure> accuracy_figures(const std::filesystem::path& dir);

/// Whether dir holds a tune's output: history.csv and tune.json (docs/tuning.md).
bool is_tune_dir(const std::filesystem::path& dir);
/// convergence.png: the objective of every feasible evaluation and the best so far against the
/// evaluation (log when positive; the infeasible ones as ticks along the top, the best marked),
/// and one panel per parameter of its scaled coordinate u with the interior rule's band (a
/// parameter best.json names at its bound in another colour); writes convergence.dat. A
/// history without rows throws NothingToDraw.
std::vector<Figure> tune_figures(const std::filesystem::path& dir);

/// A study's figures drawn as its last step: draws figures(dir) in DIR (a study's directory,
/// staged or final, that is written to `out`; `gnuplot` and `formats` as for `sgfpt plot`). A
/// figure that cannot be drawn is not fatal: returns its message naming `what` (empty when
/// drawn); a signal (io::Interrupted) is rethrown.
std::string draw_study_figures(const std::filesystem::path& dir, const std::filesystem::path& out,
                               const std::function<std::vector<Figure>(const std::filesystem::path&)>& figures,
                               const std::string& what, const std::string& gnuplot,
                               const std::vector<std::string>& formats = {"png"});

/// `sgfpt accuracy`'s figures: draws accuracy_figures(staged) in the staged directory of a study
/// being written to `out` (`gnuplot` as for `sgfpt plot --gnuplot`). A figure that cannot be
/// drawn is not fatal: returns its message (empty when drawn), for accuracy::write_study.
std::string draw_accuracy_figures(const std::filesystem::path& staged,
                                  const std::filesystem::path& out, const std::string& gnuplot,
                                  const std::vector<std::string>& formats = {"png"});

}  // namespace sgfpt::plot
