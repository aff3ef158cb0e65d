// `sgfpt accuracy STUDY.json --out DIR [--force] [--quiet] [--gnuplot PATH] [--format png,svg,pdf]` (docs/model.md §12, issue 3):
// candidate integrators against a tight CVODE reference, closed and open loop. Exit codes:
// 0 the study completed (candidate runs that failed numerically are rows with empty errors,
// listed in DIR/failures.csv), 2 an invalid study (nothing written), 3 the reference run
// failed (nothing written), 1 a file-system error.
#include <filesystem>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "format_option.hpp"
#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/plot/plot_studies.hpp>

namespace sgfpt::cli {
namespace {

struct AccuracyOptions {
  std::string file, out, gnuplot, format;
  bool force = false, quiet = false, no_timings = false, no_work_limit = false;
};

int run(const AccuracyOptions& o) {
  io::set_work_limit(!o.no_work_limit);
  const accuracy::AccuracyStudy study = accuracy::load_study(o.file);  // validates before touching disk
  std::vector<std::filesystem::path> inputs = accuracy::study_inputs(study);  // a --force must not delete them
  inputs.emplace_back(o.file);
  const io::OutputTarget out = io::check_output(o.out, io::OutputKind::accuracy, o.force, inputs);  // before the work
  accuracy::AccuracyProgress progress;
  if (!o.quiet) progress = [](const std::string& line) { io::print_quietly(stderr, io::printable(line) + "\n"); };
  accuracy::AccuracyResult result;
  try {
    result = accuracy::run_study(study, progress);
  } catch (const accuracy::ReferenceFailed& e) {
    io::print_quietly(stderr, fmt::format("{}: {}\n", study.name, io::printable(e.what())));
    return kExitRunFailed;
  }
  const double wall_time_s = result.wall_time_s;  // still said on the terminal
  if (o.no_timings) accuracy::drop_timings(result);
  const std::string figure = accuracy::write_study(
      study, result, out.resolved, o.force, [&](const std::filesystem::path& staged) {
        return plot::draw_accuracy_figures(staged, out.resolved, o.gnuplot, formats_of(o.format));
      });
  for (const std::string& w : accuracy::reference_warnings(result))
    io::print_quietly(stderr, fmt::format("warning: {}\n", io::printable(w)));
  if (!figure.empty()) io::print_quietly(stderr, fmt::format("warning: {}\n", io::printable(figure)));
  if (!o.quiet) {
    long failed = 0;
    for (const accuracy::AccuracyRow& r : result.rows) failed += r.error ? 0 : 1;
    io::print_quietly(stdout, fmt::format("{}: {} candidate runs ({} failed) in {:.1f} s -> {}\n", study.name,
                                          result.rows.size(), failed, wall_time_s, o.out));
  }
  return kExitOk;
}

const Registrar accuracy_command{{.order = 35,
                              .name = "accuracy",
                              .description = "accuracy study: candidate integrators against a tight CVODE reference, closed "
                  "and open loop (accuracy.csv, orders.csv, reference.json, work_precision.png)",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<AccuracyOptions>();
  sub.add_option("study", o->file, "accuracy study (JSON)")->required();
  sub.add_option("--out,-o", o->out, "output directory (must not exist unless --force)")->required();
  sub.add_flag("--force", o->force, "replace an existing accuracy-study directory written by sgfpt (nothing else)");
  sub.add_flag("--quiet,-q", o->quiet, "no progress lines (warnings are still printed)");
  sub.add_option("--gnuplot", o->gnuplot, "the gnuplot program (default: gnuplot on PATH)");
  add_format_option(&sub, o->format);
  sub.add_flag("--no-work-limit", o->no_work_limit, kNoWorkLimitHelp);
  sub.add_flag("--no-timings", o->no_timings,
                "leave wall times out (empty cells, null; no wall-time panel): output that does "
                "not depend on the machine, as for committed results");
  return [o] { return run(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
