// `sgfpt report DIR [--gnuplot PATH] [--quiet]`: DIR/report.md and a self-contained
// DIR/report.html for a run, suite or accuracy-study directory written by sgfpt (docs/cli.md).
// Exit codes: those of command.hpp (2 for a directory that is not one of those, or lacks its
// files: nothing is written). A missing gnuplot is said in the report, not an error.
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include <sgfpt/io/printable.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/plot/report.hpp>

namespace sgfpt::cli {
namespace {

struct ReportOptions {
  std::string dir, gnuplot;
  bool quiet = false;
};

int run(const ReportOptions& o) {
  plot::ReportResult r;
  try {
    r = plot::write_report(o.dir, o.gnuplot);
  } catch (const plot::PlotInputError& e) {
    fmt::print(stderr, "error: {}\n", io::printable(e.what()));
    return kExitBadInput;
  }
  for (const std::string& n : r.notes) fmt::print(stderr, "note: {}\n", io::printable(n));
  if (!o.quiet) fmt::print("{}\n{}\n", r.markdown.string(), r.html.string());
  return kExitOk;
}

const Registrar report_command{{.order = 45,
                              .name = "report",
                              .description = "write DIR/report.md and a self-contained DIR/report.html (tables, figures, "
                "descriptor, provenance) for a run, suite or accuracy-study directory",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<ReportOptions>();
  sub.add_option("dir", o->dir, "a run, suite or accuracy-study directory written by sgfpt")->required();
  sub.add_option("--gnuplot", o->gnuplot,
                  "the gnuplot program for figures not drawn yet (default: gnuplot on PATH)");
  sub.add_flag("--quiet,-q", o->quiet, "print nothing on success");
  return [o] { return run(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
