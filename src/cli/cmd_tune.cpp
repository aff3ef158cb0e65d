// `sgfpt tune TUNE.json --out DIR [--force | --resume] [-j N] [--require-interior] [-q]`
// (docs/tuning.md): a law's parameters tuned by one optimizer and budget over a suite of
// scenarios. Exit codes: 0 the budget spent or the optimizer stopped; 3 no evaluation feasible,
// or with --require-interior a best parameter at its bound; 2 bad input (nothing written); 1 a
// file-system error; 130/143 a signal (history.csv keeps what was evaluated: --resume goes on).
#include <filesystem>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::cli {
namespace {

struct TuneOptions {
  std::string file, out;
  bool force = false, resume = false, quiet = false, require_interior = false;
  int jobs = 0;
};

int tune_command(const TuneOptions& o) {
  const tune::TuneSpec spec = tune::load_tune(o.file);  // validates before touching disk
  tune::TuneProgress progress;
  if (!o.quiet)
    progress = [&](long index, const tune::Evaluation& e, double best) {
      io::print_quietly(stderr, tune::progress_line(spec, index, e, best));
    };
  // The directory (check, staging, resume, lock, the files): tune_into, shared with Python.
  const tune::TuneResult r = tune::tune_into(
      spec, {.out = o.out, .force = o.force, .resume = o.resume, .jobs = o.jobs, .inputs = {o.file}}, progress,
      io::interrupt_flag());

  if (!o.quiet) {
    std::string text = fmt::format("{}: {} evaluations -> {}\n", spec.name, r.history.size(), o.out);
    if (r.best >= 0) {
      const tune::Evaluation& b = r.history[static_cast<std::size_t>(r.best)];
      text += fmt::format("  best: evaluation {}, objective {}\n", r.best + 1, b.objective);
      for (std::size_t k = 0; k < spec.parameters.size(); ++k)
        text += fmt::format("  {} = {}\n", io::printable(spec.parameters[k].pointer), b.values[k]);
    }
    io::print_quietly(stdout, text);
  }
  if (r.best < 0) {
    io::print_quietly(stderr, tune::infeasible_message(spec) + "\n");
    return kExitRunFailed;
  }
  for (const std::string& p : r.at_bound)
    io::print_quietly(stderr, "warning: " + tune::at_bound_warning(spec, p) + "\n");
  return o.require_interior && !r.at_bound.empty() ? kExitRunFailed : kExitOk;
}

const Registrar tune_command_registrar{{.order = 33,
                                        .name = "tune",
                                        .description = "tune a law's parameters with one optimizer and budget over a suite of "
                                                       "scenarios (history.csv, best.json, tuned.suite.json)",
                                        .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<TuneOptions>();
  sub.add_option("tune", o->file, "tune descriptor (JSON)")->required();
  sub.add_option("--out,-o", o->out, "output directory (must not exist unless --force or --resume)")->required();
  auto* force = sub.add_flag("--force", o->force, "replace an existing tune directory written by sgfpt (nothing else)");
  auto* resume = sub.add_flag("--resume", o->resume, "continue an interrupted tune in DIR to the same result");
  force->excludes(resume);
  // Read as a long, so that any integer out of an int's range names the range (never more
  // threads than scenarios are started).
  sub.add_option_function<long>("-j,--jobs", [o](long jobs) { o->jobs = static_cast<int>(jobs); },
                                "threads for an evaluation's scenarios (default: all cores)")
      ->check(CLI::Range(0L, static_cast<long>(std::numeric_limits<int>::max())));
  sub.add_flag("--require-interior", o->require_interior, "exit 3 when a best parameter lies at its bound");
  sub.add_flag("--quiet,-q", o->quiet, "no progress lines");
  return [o] { return tune_command(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
