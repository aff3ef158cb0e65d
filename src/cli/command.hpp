// Subcommands of the `sgfpt` executable register themselves here (one file per subcommand).
// Exit codes: 0 ok, 1 file-system or internal error, 2 bad input, 3 a run ended not ok,
// 4 gnuplot missing (sgfpt plot; the data and .gp scripts are still written), 130 / 143
// stopped by SIGINT / SIGTERM.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace sgfpt::cli {

inline constexpr int kExitOk = 0, kExitIo = 1, kExitBadInput = 2, kExitRunFailed = 3;

struct Command {
  // Adds the subcommand and its options to the app; returns the action to run when it was
  // chosen (called after parsing; exceptions are turned into messages and exit codes by main).
  std::function<std::function<int()>(CLI::App&)> setup = {};
  int order = 100;  // position in --help
  // Instead of `setup` (the way sgfpt's own commands register): main adds the subcommand `name`
  // with `description` and calls `configure` on it, which adds the options and returns the
  // action, only when it is the subcommand on the command line. Building every command's
  // options cost more than the rest of `sgfpt --version` together (results/bench/README.md).
  std::string name, description;
  std::function<std::function<int()>(CLI::App&)> configure;
};

std::vector<Command>& commands();

// main's argv (null-terminated), for a command that hands its command line to another program.
char** command_line_arguments();

// --no-work-limit (run, validate, suite, accuracy): lifts the work limit of sgfpt/io/work_limit.hpp.
// The action applies it before it parses anything (and before any thread starts).
inline constexpr const char* kNoWorkLimitHelp =
    "accept runs above the work limit (1e10 integrator steps, or 1e9 control cycles of an "
    "adaptive-step integrator, per run)";

struct Registrar {
  explicit Registrar(Command c) { commands().push_back(std::move(c)); }
};

}  // namespace sgfpt::cli
