// `sgfpt suite SUITE.json --out DIR [-j N] [--resume] [--quiet] [--force] [--engine batch]`: every run of a suite
// (experiments, grids, Monte Carlo) into DIR, on N threads, or spread over MPI ranks when started
// by mpirun (by `sgfpt-mpi`, built with SGFPT_MPI, which `sgfpt` hands the command line over to).
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "max_output_option.hpp"
#include "mpi_handover.hpp"
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/suite/suite.hpp>
#include <sgfpt/suite/mpi_launch.hpp>
#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::cli {
namespace {

struct SuiteCliOptions {
  std::string file, out;
  long max_runs = suite::kDefaultMaxRuns;
  suite::SuiteOptions run;
  bool no_work_limit = false;
};

int suite(SuiteCliOptions& o) {
  io::set_work_limit(!o.no_work_limit);
  o.run.out = o.out;
  try {
    // The cheap check first: a refused DIR is said before a large suite is expanded.
    const std::filesystem::path suite_file[] = {o.file};
    suite::check_suite_output(o.run, suite_file);
    suite::check_engine(o.run);  // SGFPT_BATCH_TARGET, on every rank
    if (suite::mpi_launched()) {
      if (const suite::MpiSuiteRunner mpi = suite::mpi_suite_runner()) return mpi(o.file, o.run, o.max_runs);
      hand_over_to_mpi_executable();
      refuse_several_ranks("suite");
    }
    // Validates every run, and its estimated output, before touching disk.
    suite::SuiteOutputEstimate e;
    const suite::Suite s = suite::load_checked(
        [&](const suite::ConfigVisitor& v) { return suite::Suite::load(o.file, o.max_runs, v); }, o.run.max_output,
        "--max-output", &e);
    if (!o.run.quiet)
      io::print_quietly(stderr, fmt::format("{}: {} runs, estimated output {}\n", s.name(), s.size(), suite::output_message(s, e)));
    return suite::run_suite(s, o.run);
  } catch (const suite::SuiteUsageError& e) {
    io::print_quietly(stderr, fmt::format("error: {}\n", io::printable(e.what())));
    return kExitBadInput;
  }
}

const Registrar suite_command{{.order = 30,
                              .name = "suite",
                              .description = "run every experiment of a suite (list, grid, Monte Carlo) into DIR",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<SuiteCliOptions>();
  sub.add_option("suite", o->file, "suite file (JSON)")->required();
  sub.add_option("--out,-o", o->out, "output directory")->required();
  // Read as a long, so that any integer out of an int's range names the range (never more
  // threads than runs are started).
  sub.add_option_function<long>("-j,--jobs", [o](long jobs) { o->run.jobs = static_cast<int>(jobs); },
                                "simulations at once (default: all cores)")
      ->check(CLI::Range(0L, static_cast<long>(std::numeric_limits<int>::max())));
  auto* resume = sub.add_flag("--resume", o->run.resume, "complete an interrupted suite in DIR");
  sub.add_flag("--force", o->run.force, "replace an existing suite directory written by sgfpt (built beside it, swapped in when complete)")->excludes(resume);
  sub.add_option("--max-runs", o->max_runs, "refuse suites of more runs than this (default 1e6)")
      ->check(CLI::Range(1L, suite::kMaxRunsCeiling));
  sub.add_flag("--quiet,-q", o->run.quiet, "no progress on stderr");
  sub.add_option("--engine", o->run.engine, "scalar (default: one run at a time per thread) or batch (runs of one "
                                            "structure in lockstep, one per SIMD lane; docs/batch.md)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, suite::Engine>{{"scalar", suite::Engine::scalar},
                                                                                {"batch", suite::Engine::batch}}));
  sub.add_flag("--no-work-limit", o->no_work_limit, kNoWorkLimitHelp);
  add_max_output_option(sub, o->run.max_output);
  return [o] { return suite(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
