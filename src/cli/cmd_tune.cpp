// `sgfpt tune TUNE.json --out DIR [--force | --resume] [-j N] [--engine batch] [--require-interior] [-q]
// [--gnuplot PATH] [--format png,svg,pdf]` (docs/tuning.md): a law's parameters tuned by one
// optimizer and budget over a suite of scenarios. Exit codes: 0 the budget spent or the optimizer
// stopped; 3 no evaluation feasible, or with --require-interior a best parameter at its bound; 2
// bad input (nothing written); 1 a file-system error; 130/143 a signal (history.csv keeps what
// was evaluated: --resume goes on). Under mpirun each evaluation's scenarios spread over the ranks.
#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "format_option.hpp"
#include "mpi_handover.hpp"
#include <sgfpt/batch/batch.hpp>
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/plot/plot_studies.hpp>
#include <sgfpt/suite/suite_runner.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::cli {
namespace {

struct TuneOptions {
  std::string file, out, gnuplot, format;
  bool force = false, resume = false, quiet = false, require_interior = false;
  int jobs = 0;
  suite::Engine engine = suite::Engine::scalar;
};

// The kept evaluations as numbers (rank 0 to the others under MPI), led by -1; a single number
// >= 0 instead: the exit code rank 0 stops with before the tune began (it says why).
std::vector<double> encode(const std::vector<tune::Evaluation>& known) {
  std::vector<double> d{-1.0};
  for (const tune::Evaluation& e : known) {
    d.insert(d.end(), e.values.begin(), e.values.end());
    d.push_back(e.objective);
    d.insert(d.end(), e.constraints.begin(), e.constraints.end());
    d.push_back(static_cast<double>(e.n_failed));
    d.push_back(e.feasible ? 1.0 : 0.0);
  }
  return d;
}

std::vector<tune::Evaluation> decode(const tune::TuneSpec& spec, const std::vector<double>& d) {
  const std::size_t p = spec.parameters.size(), k = spec.constraints.size(), width = p + k + 3;
  std::vector<tune::Evaluation> known;
  for (std::size_t at = 1; at + width <= d.size(); at += width) {
    tune::Evaluation e;
    e.values.assign(d.begin() + static_cast<long>(at), d.begin() + static_cast<long>(at + p));
    e.objective = d[at + p];
    e.constraints.assign(d.begin() + static_cast<long>(at + p + 1), d.begin() + static_cast<long>(at + p + 1 + k));
    e.n_failed = static_cast<long>(d[at + p + 1 + k]);
    e.feasible = d[at + p + 2 + k] != 0.0;
    known.push_back(std::move(e));
  }
  return known;
}

int exit_code(const TuneOptions& o, const tune::TuneResult& r) {
  if (r.best < 0) return kExitRunFailed;
  return o.require_interior && !r.at_bound.empty() ? kExitRunFailed : kExitOk;
}

// A rank other than 0 under MPI: the same tune, its share of every evaluation's scenarios, no
// files and nothing said (rank 0 writes and says everything); the same exit code.
int follow(const tune::TuneSpec& spec, const TuneOptions& o, const tune::ScenarioSpread& spread) {
  std::vector<double> data;
  spread.broadcast(data);
  if (data.at(0) >= 0) return static_cast<int>(data[0]);
  const int jobs = static_cast<int>(std::min<long>(suite::resolve_jobs(o.jobs), spec.scenarios.size()));
  try {
    return exit_code(o, tune::run_tune(spec, jobs, decode(spec, data), nullptr, io::interrupt_flag(), o.engine, &spread));
  } catch (const io::Interrupted& e) {
    return 128 + e.signal();
  } catch (const io::OutputRefused&) {  // rank 0 meets it too and says it
    return kExitBadInput;
  } catch (const io::DescriptorError&) {
    return kExitBadInput;
  }
}

// The exit code main gives an exception rank 0 stops with before the tune began.
int code_of(const std::exception& e) {
  if (const auto* stopped = dynamic_cast<const io::Interrupted*>(&e)) return 128 + stopped->signal();
  if (dynamic_cast<const io::OutputRefused*>(&e) || dynamic_cast<const io::DescriptorError*>(&e)) return kExitBadInput;
  return kExitIo;
}

int tune_command(const TuneOptions& o) {
  const auto usage_error = [](const std::string& what) {
    io::print_quietly(stderr, fmt::format("error: {}\n", io::printable(what)));
    return kExitBadInput;
  };
  // Under mpirun without MPI here: handed over to sgfpt-mpi first (a signal caught before the
  // exec would be lost with this process's work).
  if (suite::mpi_launched() && !tune::mpi_spread()) {
    hand_over_to_mpi_executable();
    try {
      refuse_several_ranks("tune");
    } catch (const suite::SuiteUsageError& e) {
      return usage_error(e.what());
    }
  }
  const tune::TuneSpec spec = tune::load_tune(o.file);  // validates before touching disk
  try {
    suite::check_engine(o.engine);  // SGFPT_BATCH_TARGET
  } catch (const suite::SuiteUsageError& e) {
    return usage_error(e.what());
  }
  // Under mpirun: the scenarios spread over the ranks.
  std::unique_ptr<tune::ScenarioSpread> spread;
  if (suite::mpi_launched() && tune::mpi_spread()) spread = tune::mpi_spread()();
  if (spread && o.engine == suite::Engine::batch) {
    // One SIMD target on every rank: a batch's digits are its target's, and a narrower rank could
    // not run a batch planned for a wider one.
    const batch::Target& target = batch::best_target();
    const auto [least, greatest] = spread->extremes(static_cast<long>(target.lanes));
    if (least != greatest) {
      if (spread->rank() != 0) return kExitBadInput;
      return usage_error(fmt::format("--engine batch under mpirun needs one SIMD target on every rank; the ranks' "
                                     "targets have {} to {} lanes (this rank's: {}): set SGFPT_BATCH_TARGET to one "
                                     "every rank's CPU runs", least, greatest, target.name));
    }
  }
  if (spread && spread->rank() != 0) return follow(spec, o, *spread);

  if (o.engine == suite::Engine::batch && !o.quiet) {  // which scenarios the lanes take (planned at the start values)
    std::vector<double> start;
    for (const tune::Parameter& p : spec.parameters) start.push_back(p.start);
    const batch::Target& target = batch::best_target();
    const suite::BatchPlan plan = suite::plan_batches(
        spec.scenarios.size(), [&](long i) { return io::parse_descriptor(tune::apply(spec, static_cast<std::size_t>(i), start)); },
        target.lanes, [](long) { return true; });
    io::print_quietly(stderr, suite::plan_message(spec.scenarios, plan, fmt::format("{}, {} lanes", target.name, target.lanes)) + "\n");
  }

  tune::TuneProgress progress;
  if (!o.quiet)
    progress = [&](long index, const tune::Evaluation& e, double best) {
      io::print_quietly(stderr, tune::progress_line(spec, index, e, best));
    };
  // The directory (check, staging, resume, lock, the files): tune_into, shared with Python.
  bool began = false;
  tune::TuneOutput output{.out = o.out, .force = o.force, .resume = o.resume, .jobs = o.jobs, .inputs = {o.file},
                          .engine = o.engine, .spread = spread.get()};
  output.prepared = [&](const std::vector<tune::Evaluation>& known) {
    began = true;
    if (!spread) return;
    std::vector<double> data = encode(known);
    spread->broadcast(data);
  };
  // The convergence figure, as the last file (a figure that cannot be drawn is a warning).
  output.figures = [&](const std::filesystem::path& dir) {
    return plot::draw_study_figures(dir, o.out, plot::tune_figures, "the convergence figure", o.gnuplot, formats_of(o.format));
  };
  tune::TuneResult r;
  try {
    r = tune::tune_into(spec, output, progress, io::interrupt_flag());
  } catch (const std::exception& e) {
    if (spread && !began) {  // the other ranks stop with this rank's code (it says why)
      std::vector<double> code{static_cast<double>(code_of(e))};
      spread->broadcast(code);
    } else if (spread && spread->size() > 1 && !dynamic_cast<const io::Interrupted*>(&e) &&
               !dynamic_cast<const io::OutputRefused*>(&e) && !dynamic_cast<const io::DescriptorError*>(&e)) {
      // This rank alone (history.csv could not be written): the others wait in the next
      // evaluation. A stop, a history not this tune's or a refused value every rank meets.
      spread->abort(fmt::format("error: {}", io::printable_lines(e.what())), kExitIo);
    }
    throw;
  }
  if (!r.figure_problem.empty()) io::print_quietly(stderr, fmt::format("warning: {}\n", io::printable(r.figure_problem)));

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
  if (r.best < 0) io::print_quietly(stderr, tune::infeasible_message(spec) + "\n");
  for (const std::string& p : r.at_bound) io::print_quietly(stderr, "warning: " + tune::at_bound_warning(spec, p) + "\n");
  return exit_code(o, r);
}

const Registrar tune_command_registrar{{.order = 33,
                                        .name = "tune",
                                        .description = "tune a law's parameters with one optimizer and budget over a suite of "
                                                       "scenarios (history.csv, best.json, tuned.suite.json, convergence.png)",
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
  sub.add_option("--engine", o->engine, "scalar (default) or batch: an evaluation's batch-compatible scenarios in SIMD "
                                       "lanes, as sgfpt suite --engine batch (other digits: resume on the same engine)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, suite::Engine>{{"scalar", suite::Engine::scalar},
                                                                                {"batch", suite::Engine::batch}}));
  sub.add_flag("--require-interior", o->require_interior, "exit 3 when a best parameter lies at its bound");
  sub.add_flag("--quiet,-q", o->quiet, "no progress lines");
  sub.add_option("--gnuplot", o->gnuplot, "the gnuplot program of convergence.png (default: gnuplot on PATH)");
  add_format_option(&sub, o->format);
  return [o] { return tune_command(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
