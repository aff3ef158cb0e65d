// `sgfpt run EXPERIMENT.json --out DIR` and `sgfpt validate EXPERIMENT.json`.
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "experiment/descriptor.hpp"
#include "experiment/resolved.hpp"
#include "experiment/output_dir.hpp"
#include "experiment/run_writer.hpp"

namespace sgfpt::cli {
namespace {

namespace ex = sgfpt::experiment;

struct RunOptions {
  std::string file, out;
  bool force = false, quiet = false;
};

int run(const RunOptions& o) {
  const ExperimentConfig c = ex::load_descriptor(o.file);  // validates before touching disk
  std::vector<std::filesystem::path> inputs = ex::input_files(c);
  inputs.emplace_back(o.file);
  (void)ex::check_output(o.out, ex::OutputKind::run, o.force, inputs);  // OutputRefused: exit 2
  const RunSummary s = ex::run_experiment(c, o.out, o.force);
  if (!o.quiet) {
    fmt::print("{}: {} (t_end = {} s, {} control cycles)\n", c.name, to_string(s.status), s.t_end,
               s.control_steps);
    if (s.metric_samples)
      fmt::print("  max |e| = ({:.3e}, {:.3e}) rad, rms = ({:.3e}, {:.3e}) rad for t >= {} s\n",
                 s.max_abs_error[0], s.max_abs_error[1], s.rms_error[0], s.rms_error[1],
                 c.metrics_from);
    fmt::print("  wall time {:.3f} ms -> {}\n", s.wall_time_s * 1e3, o.out);
  }
  if (s.status != RunStatus::ok) {
    fmt::print(stderr, "{}: {}: {}\n", c.name, to_string(s.status), s.message);
    return kExitRunFailed;
  }
  return kExitOk;
}

const Registrar run_command{{[](CLI::App& app) -> std::function<int()> {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "run one experiment into DIR (series.csv, summary.json, experiment.json)");
  sub->add_option("experiment", o->file, "experiment descriptor (JSON)")->required();
  sub->add_option("--out,-o", o->out, "output directory (must not exist unless --force)")->required();
  sub->add_flag("--force", o->force, "replace an existing run directory written by sgfpt (nothing else)");
  sub->add_flag("--quiet,-q", o->quiet, "print nothing on success");
  return [o] { return run(*o); };
}, 10}};

const Registrar validate_command{{[](CLI::App& app) -> std::function<int()> {
  auto file = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("validate", "print the resolved descriptor (every default filled in), or its errors");
  sub->add_option("experiment", *file, "experiment descriptor (JSON)")->required();
  return [file] {
    std::cout << ex::to_json(ex::load_descriptor(*file)).dump(2) << "\n";
    return kExitOk;
  };
}, 20}};

}  // namespace
}  // namespace sgfpt::cli
