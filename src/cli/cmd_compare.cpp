// `sgfpt compare DIR --baseline BLOCK [--metric M] [--out FILE] [--gnuplot PATH] [--format png,svg,pdf] [--quiet]`:
// paired comparison of a suite's blocks with a baseline block (docs/suites.md, "Statistics"):
// compare.csv with compare.provenance.json beside it, the paired scatter compare.png and the
// per-block box plots distributions.png (with --out FILE.csv: FILE.provenance.json, FILE.png and
// FILE_distributions.png). Exit codes: those of command.hpp (2 for a
// directory that is not a suite's, an unknown block or metric, no shared samples, an existing
// --out file), 3 when no pair can be drawn, 4 when gnuplot is missing (the data are written).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "format_option.hpp"
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/provenance.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/suite_files.hpp>
#include <sgfpt/plot/plot.hpp>
#include <sgfpt/plot/plot_compare.hpp>

namespace sgfpt::cli {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string dir, baseline, metric, out, gnuplot, format;
  bool quiet = false;
};

int run(const CompareOptions& o) {
  fs::path csv, fig_dir;
  std::string fig_name = "compare", dist_name = "distributions";
  plot::Comparison c;
  const std::vector<std::string> formats = formats_of(o.format);
  try {
    const fs::path dir = io::real_output_path(o.dir);
    const std::optional<std::string> kind = io::marker_kind(dir);
    std::error_code ec;
    if (!fs::is_directory(dir, ec) || kind != std::optional<std::string>("suite") ||
        !fs::is_regular_file(dir / "summary.csv", ec))
      throw plot::PlotInputError(fmt::format("{} is not a complete suite directory written by sgfpt (a "
                                             "marker of kind suite and summary.csv)", o.dir));
    if (o.out.empty()) {
      // DIR/compare.* are files sgfpt writes into its suite directories (as plot's figures).
      csv = dir / io::suite_files::kCompare;
      fig_dir = dir;
    } else {
      // Elsewhere, only new files: never one sgfpt did not write, and outside every suite
      // directory (a suite's files are its own; without --out compare writes its compare.csv).
      csv = io::real_output_path(o.out);
      io::refuse_inside_a_suite(csv, o.out);
      // The name becomes the figures' names, in their scripts too: no line break, no control
      // character (a newline would end a gnuplot comment and run what follows).
      const std::string file = csv.filename().string();
      if (!plot::is_figure_text(file))
        throw plot::PlotInputError(fmt::format("--out '{}': the file name holds a control character, a line "
                                               "or paragraph separator or invalid UTF-8 (shown as \\xNN); "
                                               "expected a plain FILE.csv", plot::figure_text(file)));
      fig_dir = csv.parent_path();
      fig_name = csv.stem().string();
      dist_name = fig_name + "_distributions";
      if (!fs::is_directory(fig_dir, ec))
        throw io::OutputRefused(fmt::format("{}: no such directory", fig_dir.string()));
      std::vector<fs::path> files{csv};
      for (const std::string& name : {fig_name, dist_name})
        for (std::string_view ext : io::suite_files::kFigureEndings) files.push_back(fig_dir / (name + std::string(ext)));
      files.push_back(fig_dir / io::provenance_sidecar_name(csv.filename().string()));
      for (const fs::path& f : files)
        if (fs::symlink_status(f, ec).type() != fs::file_type::not_found)
          throw io::OutputRefused(fmt::format("{} exists; --out writes only new files ({}, and beside it "
                                              "its .provenance.json and its figures' .dat, .gp, .png, "
                                              ".svg, .pdf)", f.string(), o.out));
      if (csv.extension() != ".csv")
        throw io::OutputRefused(fmt::format("{}: --out FILE names a .csv file", o.out));
    }
    c = plot::compare_suite(dir, o.baseline, o.metric, fig_name, dist_name);
    c.figure.data.push_back({fig_name + ".dat", std::move(c.data)});
    c.distributions.data.push_back({dist_name + ".dat", std::move(c.distributions_data)});
    const fs::path sidecar = fig_dir / io::provenance_sidecar_name(csv.filename().string());
    // Every name it writes is checked before the first is written: exit 2 changes nothing.
    std::vector<fs::path> outputs{csv, sidecar};
    if (c.drawable > 0)
      for (const fs::path& p : plot::figure_outputs(fig_dir, {c.figure, c.distributions}, formats)) outputs.push_back(p);
    plot::check_outputs(outputs);
    for (const std::string& why : c.unpaired)  // before the files are written: a closed pipe must not stop it
      io::print_quietly(stderr, fmt::format("note: left out, not paired: {}\n", io::printable(why)));
    io::write_file_atomically(csv, c.csv);
    // Beside it, not in it: compare.csv stays byte-identical across machines.
    io::write_file_atomically(sidecar, io::provenance_sidecar(csv.filename().string()));
    if (o.out.empty())  // the previous comparison's figure files (sgfpt's own, in its suite directory)
      for (const std::string& name : {fig_name, dist_name})
        for (std::string_view ext : io::suite_files::kFigureEndings) io::remove_owned_file(fig_dir / (name + std::string(ext)));
    if (c.drawable == 0) {
      fmt::print(stderr, "error: {} written; no pair where both runs ended ok with values > 0: nothing to draw\n",
                 io::printable(csv.string()));
      return kExitRunFailed;
    }
    plot::draw(fig_dir, {c.figure, c.distributions}, o.gnuplot, formats);
  } catch (const plot::PlotInputError& e) {
    fmt::print(stderr, "error: {}\n", io::printable(e.what()));
    return kExitBadInput;
  } catch (const plot::GnuplotMissing& e) {
    fmt::print(stderr, "error: {}\n  data written: {}\n  script written: {}\n", io::printable(e.what()),
               io::printable(csv.string()), io::printable((fig_dir / (fig_name + ".gp")).string()));
    return plot::kExitNoGnuplot;
  }
  if (!o.quiet) {
    fmt::print("{}\n", io::printable(csv.string()));
    for (const std::string& name : {fig_name, dist_name})
      for (const std::string& format : formats) fmt::print("{}\n", io::printable((fig_dir / (name + "." + format)).string()));
  }
  return kExitOk;
}

const Registrar compare_command{{.order = 32,
                              .name = "compare",
                              .description = "paired comparison of a suite's blocks with a baseline block (same sample index): "
                 "compare.csv, compare.png and distributions.png; exit 4 if gnuplot is missing",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<CompareOptions>();
  sub.add_option("dir", o->dir, "a suite directory")->required();
  sub.add_option("--baseline", o->baseline, "the block the others are compared with")->required();
  sub.add_option("--metric", o->metric, "only this metric (e.g. max_abs_error; default: every metric)");
  sub.add_option("--out,-o", o->out, "write a new FILE.csv (and FILE.png, FILE_distributions.png beside it) "
                                      "instead of DIR/compare.csv");
  sub.add_option("--gnuplot", o->gnuplot, "the gnuplot program (default: gnuplot on PATH)");
  add_format_option(&sub, o->format);
  sub.add_flag("--quiet,-q", o->quiet, "print nothing on success");
  return [o] { return run(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
