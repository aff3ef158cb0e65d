/// @file
/// The pieces the run figures (plot_run.cpp, plot_run_laws.cpp) and the overlay figures
/// (plot_overlay.cpp) share: stacked panels, curves, the metrics marker, a joint's colour.
#pragma once

#include <string>

#include <sgfpt/plot/plot_run.hpp>

namespace sgfpt::plot::parts {

/// `rows` stacked panels sharing the time axis (time_range), titled "LABEL: what", the legends
/// in the right margin, their left edges aligned.
std::string panels(const RunPlot& r, const std::string& what, int rows = 2);
/// "set xrange [t0:t_end]" of r.span (empty when unknown): time axes end where the data do.
std::string time_range(const RunPlot& r);
/// gnuplot lines that compute, over the tracking errors of every joint, `emax` (largest |e|),
/// `escale` and `eunit` (rad, mrad, µrad, nrad or prad, so that the scaled errors are below
/// 1000) and the log panel's range [elo:ehi]: from the decade of the smallest positive |e|
/// (never below 1e-12) to the decade above emax.
std::string error_stats(const RunPlot& r);
/// From `emax` (the largest |e| in rad), `escale` and `eunit` as in error_stats.
std::string error_unit();
/// The log-scale |e_j| panel (bottom of the tracking figures), after error_stats.
std::string log_error_panel(const RunPlot& r);
/// "DATA using SPEC with lines STYLE lc rgb 'COLOR' title 'TITLE'".
std::string curve(const std::string& data, const std::string& using_spec, const char* color,
                  const std::string& title, const std::string& style = "");
/// The dotted vertical line at r.metrics_from with its label (empty when it is 0).
std::string metrics_marker(const RunPlot& r);
/// The dark colour of annotations (reference lines, markers): Okabe–Ito black.
inline constexpr const char* kInk = "#000000";
/// The colour of joint j (1-based) and of the k-th curve in turn: kColors[(j - 1) % 7] (the
/// yellow, hard to read on white, is left out).
const char* colour(int j);
/// The gnuplot lines that start panel `row` (0-based) of `rows`: no x tic labels but on the
/// bottom panel, which gets them and the time axis label.
std::string x_axis(int row, int rows);

}  // namespace sgfpt::plot::parts
