// Under mpirun, `sgfpt` (which has no MPI) replaces itself by `sgfpt-mpi` beside it, with the
// same arguments (the launcher's environment, which MPI_Init reads, is kept): `suite` and `tune`.
// Only the command itself: a command of a user's own (sgfpt::cli and their kinds) would lose the
// kinds, and links sgfpt::cli_mpi instead.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>

#include <fmt/format.h>

#include "command.hpp"
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/io_error.hpp>
#include <sgfpt/suite/mpi_launch.hpp>
#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::cli {

inline constexpr const char* kHandedOver = "SGFPT_MPI_HANDED_OVER";  // at most one hand-over per process tree

/// Execs sgfpt-mpi beside this `sgfpt`; returns when there is nothing to hand over to.
inline void hand_over_to_mpi_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || self.filename() != "sgfpt" || std::getenv(kHandedOver)) return;
  const std::filesystem::path mpi = self.parent_path() / "sgfpt-mpi";
  if (!std::filesystem::is_regular_file(mpi, ec) || std::filesystem::equivalent(self, mpi, ec)) return;
  ::setenv(kHandedOver, "1", 1);
  io::throw_if_interrupted("before the hand-over to sgfpt-mpi");  // exec would lose the signal
  ::execv(mpi.c_str(), command_line_arguments());
  throw io::IoError(fmt::format("cannot start {}: {}", mpi.string(), std::strerror(errno)));
}

/// Under mpirun without MPI every rank would do the whole `what` (a suite, a tune) into the same
/// DIR: one rank does it on threads, several are refused (SuiteUsageError: exit 2).
inline void refuse_several_ranks(std::string_view what) {
  if (const long ranks = suite::launched_ranks(); ranks > 1)
    throw suite::SuiteUsageError(fmt::format(
        "started by mpirun with {} ranks, but this executable has no MPI scheduler: each rank would "
        "run the whole {}. Use sgfpt-mpi (a build with -DSGFPT_MPI=ON), or link sgfpt::cli_mpi "
        "into a command of your own (docs/extending.md)", ranks, what));
}

}  // namespace sgfpt::cli
