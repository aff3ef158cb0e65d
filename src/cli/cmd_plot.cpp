// `sgfpt plot DIR | RUN1 RUN2 ... --overlay --out DIR | --fixed-point SIGMOID.json --out DIR |
//  --fuzzy MODEL.json --out DIR | --paper DIR [--gnuplot PATH] [--format png,svg,pdf]`: figures drawn by gnuplot, each beside its .gp script.
// Exit codes: those of command.hpp, 3 when there is nothing to draw (a run without data rows, a
// suite without metrics), plus 4 when gnuplot is missing (the data and the .gp scripts are
// written all the same, so `gnuplot NAME.gp` can draw them later).
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "format_option.hpp"
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/plot/plot.hpp>
#include <sgfpt/plot/plot_overlay.hpp>
#include <sgfpt/plot/plot_paper.hpp>

namespace sgfpt::cli {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::vector<std::string> dirs;
  std::string fixed_point, fuzzy, out, paper, gnuplot, format;
  bool overlay = false, quiet = false;
};

int run(const PlotOptions& o) {
  const int modes = !o.dirs.empty() + !o.fixed_point.empty() + !o.fuzzy.empty() + !o.paper.empty();
  if (modes != 1) {
    fmt::print(stderr, "error: give exactly one of DIR (RUN... with --overlay), --fixed-point, --fuzzy, --paper\n");
    return kExitBadInput;
  }
  if (o.overlay && o.dirs.size() < 2) {
    fmt::print(stderr, "error: --overlay draws two or more run directories (RUN1 RUN2 ... --overlay --out DIR)\n");
    return kExitBadInput;
  }
  if (!o.overlay && o.dirs.size() > 1) {
    fmt::print(stderr, "error: {} directories given; one DIR is drawn at a time, several runs only "
                       "with --overlay --out DIR\n", o.dirs.size());
    return kExitBadInput;
  }
  if ((o.overlay || !o.fixed_point.empty() || !o.fuzzy.empty()) == o.out.empty()) {
    fmt::print(stderr, "error: --out DIR goes with --overlay, --fixed-point or --fuzzy (and only with them)\n");
    return kExitBadInput;
  }
  const std::vector<std::string> formats = formats_of(o.format);
  fs::path dir;
  std::vector<plot::Figure> figures;
  std::string table;
  try {
    // Every figure is made in memory first and nothing is created or written until the input
    // proved good and every name to be written was checked (draw): exit 2 changes nothing.
    bool fresh = false;  // dir does not exist yet: created (with its missing parents) and marked at the end
    io::OutputKind kind = io::OutputKind::plot;
    std::vector<plot::DataFile> files;  // written beside the figures (the paper's)
    if (o.overlay) {
      // As --fixed-point: a new directory or a plot directory of sgfpt's own.
      dir = io::check_file_directory(o.out, io::OutputKind::plot, fresh);
      std::vector<fs::path> runs(o.dirs.begin(), o.dirs.end());
      figures = plot::prepare_overlay(runs);
    } else if (!o.dirs.empty()) {
      // Figures go only into a directory sgfpt wrote (a run, a suite, a study).
      const std::string& in = o.dirs.front();
      dir = io::real_output_path(in);
      const std::optional<std::string> marker = io::marker_kind(dir);
      if (fs::is_directory(dir) && (!marker || (*marker != "run" && *marker != "suite" && *marker != "accuracy" && *marker != "tune")))
        throw io::OutputRefused(fmt::format(
            "{} is not a run, suite, accuracy-study or tune directory written by sgfpt ({}); plot writes "
            "its figures only into those", in, marker ? "it is a " + *marker + " directory"
                                                      : std::string("no valid sgfpt marker")));
      figures = plot::prepare_directory(dir);
    } else if (!o.paper.empty()) {
      // The paper's figure set: into a directory marked for it, or one that holds none of the
      // files it writes yet (it is then marked).
      dir = io::real_output_path(o.paper);
      io::refuse_inside_a_suite(dir, o.paper);
      kind = io::OutputKind::paper;
      const std::optional<std::string> marker = io::marker_kind(dir);
      if (fs::is_directory(dir) && marker != std::optional<std::string>("paper")) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir, ec)) {
          const std::string name = e.path().filename().string();
          if (name.starts_with("fig") || name == "data" || name == "summary.md")
            throw io::OutputRefused(fmt::format(
                "{} holds {} but no sgfpt paper marker; plot --paper writes only into a directory "
                "it made (or one without its files)", o.paper, name));
        }
        if (marker)
          throw io::OutputRefused(fmt::format("{} is an sgfpt {} directory, not a paper figure set", o.paper, *marker));
      }
      fresh = !fs::exists(dir);
      plot::PaperSet set = plot::prepare_paper(dir);
      figures = std::move(set.figures);
      table = std::move(set.table);
      files = std::move(set.files);
    } else {
      // A new directory or a plot directory of sgfpt's own: nothing else is written into.
      dir = io::check_file_directory(o.out, io::OutputKind::plot, fresh);
      figures = o.fuzzy.empty() ? plot::prepare_fixed_point(o.fixed_point) : plot::prepare_fuzzy(o.fuzzy);
    }
    std::vector<fs::path> outputs = plot::figure_outputs(dir, figures, formats);
    for (const plot::DataFile& f : files) outputs.push_back(dir / f.name);
    plot::check_outputs(outputs, files.empty() ? std::vector<fs::path>{} : std::vector<fs::path>{dir / "data"});
    if (fresh) io::prepare_file_directory(dir, kind);  // creates and marks it
    else if (kind == io::OutputKind::paper && !io::marker_kind(dir)) io::write_marker(dir, kind);  // before its files: they are recorded
    if (!files.empty()) io::create_owned_directories(dir / "data");
    for (const plot::DataFile& f : files) io::write_file_atomically(dir / f.name, f.text);
    if (!table.empty() && !o.quiet) fmt::print("{}\n", table);
    plot::draw(dir, figures, o.gnuplot, formats);
  } catch (const plot::PlotInputError& e) {
    fmt::print(stderr, "error: {}\n", io::printable(e.what()));
    return kExitBadInput;
  } catch (const plot::NothingToDraw& e) {
    fmt::print(stderr, "error: {}\n", io::printable(e.what()));
    return kExitRunFailed;
  } catch (const plot::GnuplotMissing& e) {
    fmt::print(stderr, "error: {}\n", io::printable(e.what()));
    for (const plot::Figure& f : figures)
      fmt::print(stderr, "  script written: {}\n", io::printable((dir / (f.name + ".gp")).string()));
    return plot::kExitNoGnuplot;
  }
  if (!o.quiet)
    for (const plot::Figure& f : figures)
      for (const std::string& format : formats) fmt::print("{}\n", io::printable((dir / (f.name + "." + format)).string()));
  return kExitOk;
}

const Registrar plot_command{{.order = 40,
                              .name = "plot",
                              .description = "draw figures with gnuplot (PNG; SVG and PDF with --format) (a run, suite or accuracy directory; a sigmoid's "
              "fixed points; a fuzzy model; the paper's figure set); exit 4 if gnuplot is missing",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<PlotOptions>();
  sub.add_option("dir", o->dirs,
                  "a run, suite or accuracy-study directory; with --overlay, two or more run "
                  "directories");
  sub.add_flag("--overlay", o->overlay,
                "draw the runs DIR... (plants of the same joint count) in one figure of the "
                "tracking errors and one of the torques, into --out");
  sub.add_option("--fixed-point", o->fixed_point,
                  "sigmoid object as at /controller/adaptation/sigmoid (or a descriptor), a JSON "
                  "file or the object itself ('{\"kind\": ...}'): draw F(x), the identity and the "
                  "fixed points into --out");
  sub.add_option("--fuzzy", o->fuzzy,
                  "model object as at /controller/model (or a descriptor), a JSON file or the "
                  "object itself: draw sin, mu_s, cos, mu_c into --out; or a .fll/.fis file: its input sets and input-output curve");
  sub.add_option("--out,-o", o->out, "output directory for --overlay / --fixed-point / --fuzzy");
  sub.add_option("--paper", o->paper,
                  "paper results directory (the six paper runs in DIR/runs/ or DIR/): draw "
                  "fig01..fig14 and write summary.md");
  sub.add_option("--gnuplot", o->gnuplot, "the gnuplot program (default: gnuplot on PATH)");
  add_format_option(&sub, o->format);
  sub.add_flag("--quiet,-q", o->quiet, "print nothing on success");
  return [o] { return run(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
