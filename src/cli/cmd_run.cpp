// `sgfpt run EXPERIMENT.json --out DIR` (`sgfpt validate` is cmd_validate.cpp).
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command.hpp"
#include "max_output_option.hpp"
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/io/work_limit.hpp>

namespace sgfpt::cli {
namespace {

struct RunOptions {
  std::string file, out;
  bool force = false, quiet = false, no_work_limit = false;
  double max_output = io::kDefaultMaxOutput;
};

int run(const RunOptions& o) {
  io::set_work_limit(!o.no_work_limit);
  const ExperimentConfig c = io::load_descriptor(o.file);  // validates before touching disk
  io::check_output_limit(c, o.max_output, "--max-output");
  std::vector<std::filesystem::path> inputs = io::input_files(c);
  inputs.emplace_back(o.file);
  const io::OutputTarget out = io::check_output(o.out, io::OutputKind::run, o.force, inputs);
  io::throw_if_interrupted("before the run started");
  const RunSummary s = io::run_experiment(c, out.resolved, o.force);
  if (!o.quiet) {  // the run is written: a closed stdout changes nothing
    std::string text = fmt::format("{}: {} (t_end = {} s, {} control cycles)\n", io::printable(c.name),
                                   to_string(s.status), s.t_end, s.control_steps);
    // docs/model.md §10, §16 over the window, then over the whole run (§16.2).
    const auto window = [&text](const MetricValues& m, const std::string& over) {
      if (!m.metric_samples) return;
      text += fmt::format("  {}:\n    max |e| = ({:.3e}) rad, rms = ({:.3e}) rad\n", over,
                          fmt::join(m.max_abs_error, ", "), fmt::join(m.rms_error, ", "));
      text += fmt::format("    iae = ({:.3e}) rad s, ise = ({:.3e}) rad^2 s\n", fmt::join(m.iae, ", "),
                          fmt::join(m.ise, ", "));
      text += fmt::format("    effort = ({:.3e}) (N m)^2 s, max |Q| = ({:.3e}) N m, torque variation = ({:.3e}) N m\n",
                          fmt::join(m.effort, ", "), fmt::join(m.max_abs_torque, ", "),
                          fmt::join(m.torque_variation, ", "));
    };
    window(s, fmt::format("for t >= {} s (metrics.from)", c.metrics_from));
    window(s.whole_run, "over the whole run (the *_run metrics)");
    text += fmt::format("  wall time {:.3f} ms -> {}\n", s.wall_time_s * 1e3, o.out);
    io::print_quietly(stdout, text);
  }
  if (s.status != RunStatus::ok) {
    io::print_quietly(stderr, fmt::format("{}: {}: {}\n", io::printable(c.name), to_string(s.status),
                                          io::printable(s.message)));
    return kExitRunFailed;
  }
  return kExitOk;
}

const Registrar run_command{{.order = 10,
                              .name = "run",
                              .description = "run one experiment into DIR (series.csv or series.npy, summary.json, experiment.json)",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<RunOptions>();
  sub.add_option("experiment", o->file, "experiment descriptor (JSON)")->required();
  sub.add_option("--out,-o", o->out, "output directory (must not exist unless --force)")->required();
  sub.add_flag("--force", o->force, "replace an existing run directory written by sgfpt (nothing else)");
  sub.add_flag("--quiet,-q", o->quiet, "print nothing on success");
  sub.add_flag("--no-work-limit", o->no_work_limit, kNoWorkLimitHelp);
  add_max_output_option(sub, o->max_output);
  return [o] { return run(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
