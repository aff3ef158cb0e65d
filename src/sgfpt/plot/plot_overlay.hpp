/// @file
/// `sgfpt plot RUN1 RUN2 … --overlay --out DIR`: several runs of plants with the same joint
/// count in one figure of the tracking errors and one of the torques, each run's curves in its
/// own colour, labelled by its law (docs/cli.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/plot/plot_run.hpp>

namespace sgfpt::plot {

/// The legend label of a run in an overlay: its law, with the adaptation kind for fpt
/// ("fpt/sgfpt", "fpt/none", "slotine_li", "sliding_mode").
std::string law_label(const RunPlot& r);

/// The legend labels of the runs of an overlay: law_label, or "NAME (LAW)" for runs whose law
/// label another run shares (NAME: the experiment's name, else `dirs`' last component), made
/// unique by " #k" if they still repeat.
std::vector<std::string> overlay_labels(const std::vector<RunPlot>& runs,
                                        const std::vector<std::filesystem::path>& dirs);

/// Checks the run directories (each a run of a law plot knows, with data rows, all with the same
/// joint count) and returns the figures overlay_error (e_j and |e_j| on a log scale, one row of
/// panels per joint) and overlay_torque (Q_j, one panel per joint), the first with the data both
/// read, overlay_K.csv (t, e1..en, Q1..Qn of run K, K from 1). Writes nothing. Throws
/// PlotInputError (fewer than two runs, not a run, another joint count, an unknown layout),
/// NothingToDraw (a run without data rows).
std::vector<Figure> prepare_overlay(const std::vector<std::filesystem::path>& runs);

}  // namespace sgfpt::plot
