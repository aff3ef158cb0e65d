// The `sgfpt` command: thin; every subcommand parses, validates and hands over to the library.
// Exit codes: 0 ok, 1 file-system or internal error, 2 bad input, 3 a run ended not ok.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "experiment/descriptor.hpp"
#include "experiment/descriptor_error.hpp"
#include "experiment/resolved.hpp"
#include "experiment/run_writer.hpp"

namespace {

namespace ex = sgfpt::experiment;

constexpr int kExitIo = 1, kExitBadInput = 2, kExitRunFailed = 3;

void print_issues(const ex::DescriptorError& e, const std::string& file) {
  for (const ex::Issue& i : e.issues())
    fmt::print(stderr, "error: {}: {}: {}\n", file, i.pointer.empty() ? "/" : i.pointer, i.message);
}

int cmd_validate(const std::string& file) {
  const sgfpt::ExperimentConfig c = ex::load_descriptor(file);
  std::cout << ex::to_json(c).dump(2) << "\n";
  return 0;
}

int cmd_run(const std::string& file, const std::string& out, bool force, bool quiet) {
  const sgfpt::ExperimentConfig c = ex::load_descriptor(file);
  if (std::filesystem::exists(out) && !force) {
    fmt::print(stderr, "error: {} exists; pass --force to replace it\n", out);
    return kExitBadInput;
  }
  const sgfpt::RunSummary s = ex::run_experiment(c, out, force);
  if (!quiet) {
    fmt::print("{}: {} (t_end = {} s, {} control cycles)\n", c.name, sgfpt::to_string(s.status),
               s.t_end, s.control_steps);
    if (s.metric_samples)
      fmt::print("  max |e| = ({:.3e}, {:.3e}) rad, rms = ({:.3e}, {:.3e}) rad for t >= {} s\n",
                 s.max_abs_error[0], s.max_abs_error[1], s.rms_error[0], s.rms_error[1],
                 c.metrics_from);
    fmt::print("  wall time {:.3f} ms -> {}\n", s.wall_time_s * 1e3, out);
  }
  if (s.status != sgfpt::RunStatus::ok) {
    fmt::print(stderr, "{}: {}\n", sgfpt::to_string(s.status), s.message);
    return kExitRunFailed;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sgfpt — adaptive control by sigmoid generated fixed point transformations"};
  app.set_version_flag("--version", "sgfpt 0.1.0");
  app.require_subcommand(1);

  std::string file, out;
  bool force = false, quiet = false;
  CLI::App* run = app.add_subcommand("run", "run one experiment (series.csv, summary.json, experiment.json)");
  run->add_option("experiment", file, "experiment descriptor (JSON)")->required();
  run->add_option("--out,-o", out, "output directory (must not exist unless --force)")->required();
  run->add_flag("--force", force, "replace an existing output directory");
  run->add_flag("--quiet,-q", quiet, "print nothing on success");
  CLI::App* validate = app.add_subcommand("validate", "print the resolved descriptor, or its errors");
  validate->add_option("experiment", file, "experiment descriptor (JSON)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run) return cmd_run(file, out, force, quiet);
    if (*validate) return cmd_validate(file);
  } catch (const ex::DescriptorError& e) {
    print_issues(e, file);
    return kExitBadInput;
  } catch (const ex::IoError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitIo;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return kExitIo;
  }
  return 0;
}
