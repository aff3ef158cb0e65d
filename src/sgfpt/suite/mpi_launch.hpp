/// @file
/// Which scheduler runs a suite: the MPI one when the process was started by mpirun/mpiexec and
/// the executable has it (`sgfpt-mpi`, built with -DSGFPT_MPI=ON, registers it), the threads of
/// run_suite otherwise. Nothing here needs MPI, so `sgfpt` itself loads none of its libraries.
#pragma once

#include <filesystem>

#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::suite {

/// Whether this process was started by mpirun/mpiexec (OpenMPI or a PMI launcher), read from
/// the environment the launcher sets.
bool mpi_launched();

/// The number of ranks the launcher's environment gives (the largest of its size variables, or
/// a PMIx rank + 1); 0 when it gives none.
long launched_ranks();

/// run_suite_mpi's signature (mpi/suite_mpi.hpp).
using MpiSuiteRunner = int (*)(const std::filesystem::path& suite_file, const SuiteOptions& o,
                               long max_runs);

/// This executable's MPI scheduler; null unless one registered itself (src/cli/mpi/).
MpiSuiteRunner& mpi_suite_runner();

}  // namespace sgfpt::suite
