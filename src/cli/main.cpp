// The `sgfpt` command: thin; each subcommand (cmd_*.cpp) parses its options and hands over to
// the library. Errors at the edge become one clear message and an exit code.
#include <algorithm>
#include <csignal>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "command.hpp"
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/provenance.hpp>
#include <sgfpt/io/run_writer.hpp>

namespace sgfpt::cli {
std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

namespace {
char** main_argv = nullptr;  // set first thing in main
}  // namespace
char** command_line_arguments() { return main_argv; }
}  // namespace sgfpt::cli

int main(int argc, char** argv) {
  namespace cli = sgfpt::cli;
  namespace io = sgfpt::io;
  io::set_command_line(argc, argv);  // the outputs' provenance: argv and the start time
  cli::main_argv = argv;
  CLI::App app{"sgfpt — adaptive control by sigmoid generated fixed point transformations"};
  app.set_version_flag("--version", std::string("sgfpt ") + io::version());
  app.require_subcommand(1);

  auto& cmds = cli::commands();
  std::stable_sort(cmds.begin(), cmds.end(), [](auto& a, auto& b) { return a.order < b.order; });
  // The only options before a subcommand are --help and --version, so the first argument that
  // is not an option names it.
  std::string_view chosen;
  for (int i = 1; i < argc; ++i)
    if (argv[i][0] != '-') {
      chosen = argv[i];
      break;
    }
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (const cli::Command& c : cmds) {
    if (!c.configure) {
      const size_t before = app.get_subcommands({}).size();
      auto action = c.setup(app);
      actions.emplace_back(app.get_subcommands({})[before], std::move(action));
      continue;
    }
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    if (c.name == chosen) actions.emplace_back(sub, c.configure(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? cli::kExitOk : cli::kExitBadInput;
  }
  io::install_interrupt_handlers();
  // A closed pipe (`sgfpt suite ... 2>&1 | head -1`) must not kill the work: writes to it fail
  // with EPIPE instead, which progress and messages drop (io/console.hpp).
  std::signal(SIGPIPE, SIG_IGN);
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const io::DescriptorError& e) {
    for (const io::Issue& i : e.issues())
      io::print_quietly(stderr, fmt::format("error: {}: {}\n", i.pointer.empty() ? "/" : io::printable(i.pointer),
                                            io::printable(i.message)));
    return cli::kExitBadInput;
  } catch (const io::OutputRefused& e) {
    io::print_quietly(stderr, fmt::format("error: {}\n", io::printable_lines(e.what())));  // a list of paths: one a line
    return cli::kExitBadInput;
  } catch (const io::Interrupted& e) {
    io::print_quietly(stderr, io::printable(e.what()) + "\n");
    return 128 + e.signal();
  } catch (const io::IoError& e) {
    io::print_quietly(stderr, fmt::format("error: {}\n", io::printable_lines(e.what())));
    return cli::kExitIo;
  } catch (const std::system_error& e) {
    // A command's own output (a listing, a table) on a closed pipe: it ends there, as SIGPIPE
    // ended it before, with nothing to say.
    if (e.code() == std::errc::broken_pipe) return 128 + SIGPIPE;
    io::print_quietly(stderr, fmt::format("internal error: {}\n", io::printable(e.what())));
    return cli::kExitIo;
  } catch (const std::exception& e) {
    io::print_quietly(stderr, fmt::format("internal error: {}\n", io::printable(e.what())));
    return cli::kExitIo;
  }
  return cli::kExitOk;
}
