/// @file
/// Figures drawn by gnuplot (issue 5): each figure is a gnuplot script NAME.gp kept beside its
/// images (NAME.png; NAME.svg, NAME.pdf on request), reading its data in place by relative
/// path, so that `cd DIR && gnuplot NAME.gp` redraws it after a user restyles it. This layer
/// writes the scripts and runs gnuplot; what to draw is decided by plot_run, plot_suite,
/// plot_accuracy, plot_sigmoid and plot_paper.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sgfpt::plot {

/// Exit code of `sgfpt plot` when gnuplot cannot be found or started (data and scripts are
/// written all the same). The other codes are those of cli/command.hpp.
inline constexpr int kExitNoGnuplot = 4;

/// gnuplot is missing (not on PATH, or --gnuplot names no executable file).
class GnuplotMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The directory holds nothing `sgfpt plot` can draw, or its data is malformed (exit 2).
class PlotInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The data holds nothing to draw: a run without data rows, a suite whose runs have no metrics
/// (exit 3, as for a run that did not end ok; nothing is written).
class NothingToDraw : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The image formats a figure can be drawn in (`--format`), by gnuplot's pngcairo, svg and
/// pdfcairo terminals; NAME.png is the default.
inline constexpr const char* kFormats[] = {"png", "svg", "pdf"};

/// The formats of a `--format` list: a comma-separated, non-empty subset of kFormats in any
/// order, each at most once. Throws PlotInputError naming `option` and the accepted values.
std::vector<std::string> parse_formats(std::string_view list, std::string_view option = "--format");

/// The lines that choose the terminal by the script variable `fmt` (which script_text's
/// preamble sets: 'png' unless set with `-e`) at a canvas of width x height (pixels for PNG and SVG; the same size at 72 points per
/// inch for PDF, so that all three have one layout) and open `out`.
std::string terminal(int width, int height, std::string_view font, double linewidth);

/// A file sgfpt writes for a figure to read (its .dat), or beside the figures (the paper's
/// data/ and summary.md): its path relative to the output directory and its text.
struct DataFile {
  std::string name;  ///< e.g. "g_metrics.dat", "data/affine_adaptive.csv"
  std::string text;  ///< the whole file
};

/// One figure: NAME.png (NAME.svg, NAME.pdf) drawn by NAME.gp in a directory. `body` is the
/// gnuplot text after the common preamble (terminal 1200x800, output, CSV separator, grid).
/// The figures are made in memory, data included, and written only once every name they
/// write has been checked (draw), so that a refusal leaves the directory as it was.
struct Figure {
  std::string name;  ///< NAME: the files NAME.gp and NAME.png
  std::string body;  ///< the gnuplot text after the common preamble
  std::vector<DataFile> data = {};  ///< what its script reads that sgfpt writes (none: it reads CSV in place)
};

/// The files that drawing `figures` in every one of `formats` writes into DIR: each figure's
/// data, NAME.gp and NAME.F per format, in that order.
std::vector<std::filesystem::path> figure_outputs(const std::filesystem::path& dir,
                                                  const std::vector<Figure>& figures,
                                                  const std::vector<std::string>& formats);

/// Throws io::OutputRefused, listing up to ten of them, when any of `paths` exists and is not
/// sgfpt's (io::check_claim: a file the manifest of its directory does not record); records
/// and writes nothing. `directories` are claimed as directories.
void check_outputs(const std::vector<std::filesystem::path>& paths,
                   const std::vector<std::filesystem::path>& directories = {});

/// Writes each figure's data files into DIR (atomically, each claimed in DIR's manifest).
void write_data(const std::filesystem::path& dir, const std::vector<Figure>& figures);

/// The complete script of a figure: a comment saying how to redraw it, the preamble, the body.
/// The format is the variable `fmt` (default 'png') and the output file the variable `out`
/// (default NAME.fmt), so a caller can render any format to a temporary name with
/// `gnuplot -e "fmt='pdf'; out='...'" NAME.gp`.
std::string script_text(const Figure& f);

/// Writes DIR/NAME.gp for each figure (atomically). Throws IoError.
void write_scripts(const std::filesystem::path& dir, const std::vector<Figure>& figures);

/// The gnuplot program to run: `requested` when non-empty (it must be an executable file; a name
/// without '/' is looked up on PATH), else "gnuplot" on PATH. Throws GnuplotMissing with a message
/// that says how to install it.
std::string find_gnuplot(const std::string& requested);

/// For each format F: runs `gnuplot -e "fmt='F'; out='<tmp>'" NAME.gp` in DIR (posix_spawn, no
/// shell), checks its exit status and renames the temporary image to DIR/NAME.F. Throws IoError
/// when gnuplot fails or writes no image.
void render(const std::string& gnuplot, const std::filesystem::path& dir, const std::string& name,
            const std::vector<std::string>& formats = {"png"});

/// What a signal says when it stops the making of a figure's data (the loops over the rows of a
/// large summary.csv or series poll io::throw_if_interrupted with it).
inline constexpr const char* kDrawing = "while the figures' data were made";

/// Text from data (a grid value, a run's or a block's name, a pointer, a file name) made safe
/// for a figure: every C0 control (line breaks and tab included), DEL, C1 control (U+0080 to
/// U+009F), U+2028, U+2029 and byte of invalid UTF-8 written as `\xNN` per byte
/// (io::printable, plus the two separators). gnuplot ends a command or a comment at a raw line
/// break, and cairo draws C1 controls and the separators as giant glyphs or breaks the line.
/// Every label and title of a script (quote) and every text field of a .dat (dat_field) goes
/// through it; figure_text(figure_text(s)) == figure_text(s).
std::string figure_text(std::string_view text);
/// A text field of a figure's .dat file (CSV read by gnuplot): figure_text with ',' written as
/// ';' and '"' as '\'' (a field that starts with a quote would take in the rest of the row).
std::string dat_field(std::string_view text);
/// Whether `text` is as figure_text writes it: no control character, separator or invalid
/// UTF-8 (a name that is to become a file and figure name must be).
bool is_figure_text(std::string_view text);

/// Helpers for writing scripts.
/// A gnuplot single-quoted string of figure_text(text) (no substitution happens inside one:
/// neither backquotes nor macros; a quote is doubled).
std::string quote(std::string_view text);
std::string number(double x);                        ///< shortest round-trip text
std::string title_line(std::string_view title);      ///< "set title '...' noenhanced\n"
/// The line colours, one per curve in turn (the Okabe–Ito palette, readable by colour-blind readers).
inline constexpr const char* kColors[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                          "#e69f00", "#56b4e9", "#000000", "#f0e442"};

}  // namespace sgfpt::plot
