/// @file
/// `sgfpt plot` (issue 5): what to draw for a directory of results, for a sigmoid, for a fuzzy
/// model, and for the paper's figure set. Each prepare_* function makes its figures in memory,
/// with the data files they need (a figure that can read existing CSV in place has none), and
/// writes nothing; draw() checks every name it will write, then writes the data and every .gp
/// script and then runs gnuplot on each, so that the scripts and data exist even when gnuplot
/// does not, and a refusal (a file sgfpt did not write in the way) leaves the directory as it was.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {

/// The figures of DIR, by what it holds: a run (series.csv + summary.json + experiment.json), a
/// suite (summary.csv + suite.json), an accuracy study (accuracy.csv); several if it holds
/// several. Throws PlotInputError when it holds none of them.
std::vector<Figure> prepare_directory(const std::filesystem::path& dir);

/// F(x), the identity and the fixed points of a sigmoid object (as at
/// /controller/adaptation/sigmoid of a descriptor): the figure NAME with its data NAME.dat and
/// NAME_points.dat (fixed_point.{dat,gp,png} by default). `sigmoid`
/// is a file's path or, when it starts with '{', the object's JSON text itself (named `option`
/// in messages). Descriptor problems throw DescriptorError with pointers relative to the
/// object's root.
std::vector<Figure> prepare_fixed_point(const std::string& sigmoid,
                                        const std::string& name = "fixed_point",
                                        const std::string& option = "--fixed-point");

/// sin, mu_s, cos, mu_c of a model object (as at /controller/model; a path or inline JSON text
/// as for prepare_fixed_point): the figure NAME with NAME.dat and NAME_nodes.dat (fuzzy.*).
std::vector<Figure> prepare_fuzzy(const std::string& model,
                                  const std::string& name = "fuzzy",
                                  const std::string& option = "--fuzzy");

/// A .fll/.fis file given to prepare_fuzzy (by its extension) goes here instead: its input
/// sets and input–output curve: the figure NAME with NAME.dat; PlotInputError for a bad file.
std::vector<Figure> prepare_fuzzy_file(const std::string& file, const std::string& name = "fuzzy");

/// Checks every file it will write (figure_outputs; OutputRefused, nothing written, when one is
/// not sgfpt's), writes the data and scripts of `figures` into DIR and, unless gnuplot is
/// missing, draws each in every one of `formats` (kFormats). Throws GnuplotMissing (after
/// writing the data and scripts), IoError.
void draw(const std::filesystem::path& dir, const std::vector<Figure>& figures,
          const std::string& gnuplot, const std::vector<std::string>& formats = {"png"});

}  // namespace sgfpt::plot
